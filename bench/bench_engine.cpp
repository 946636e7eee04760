// Benchmarks of the engine (issue 6; figures and flop counts in bench/README.md):
//   (a) one evaluation of the model's right-hand side,
//   (b) one integrator step, classic Euler and adaptive Dormand-Prince,
//   (c) the complete 1965 MARINER standard set, classic and adaptive, and the writing of
//       its longest output, the classic spiral's history CSV;
//   (e) the MMG model (issue 13): one right-hand side of the KVLCC2 7 m model, and its
//       standard set; the Abkowitz right-hand side through the HullModel facade.

#include <stdexcept>
#include <benchmark/benchmark.h>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "shipman/core/atomic_file.hpp"
#include "heap_tuning.hpp"
#include "shipman/core/units.hpp"
#include "shipman/integrate/classic_euler.hpp"
#include "shipman/integrate/dopri5.hpp"
#include "shipman/io/history_csv.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/abkowitz.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/model/mmg.hpp"
#include "shipman/prediction.hpp"

namespace {

using namespace shipman;

// The heap as the CLI sets it (before main(), which benchmark_main supplies): without it the
// classic set's large trajectories come from fresh mmap'ed memory at every iteration and
// fault it in 4 KiB pages (bench/README.md).
const bool kHeapTuned = (back_heap_with_huge_pages(), true);

const ShipFile& mariner_file() {
  static const ShipFile file = load_ship_file(std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/mariner.toml");
  return file;
}

/// The model with the fitted X coefficients, as predict() builds it.
const AbkowitzModel& mariner_model() {
  static const AbkowitzModel model =
      *prediction_model(predict(mariner_file().ship, PredictionSpec{}, PredictionOptions{})).get_if<AbkowitzModel>();
  return model;
}

/// The non-zero right-hand-side terms of `c` (the mass terms left out).
std::size_t rhs_term_count(const Coefficients& c) {
  std::size_t n = 0;
  for (const Term& t : c.terms()) n += !t.monomial.is_mass_term() && t.value != 0;
  return n;
}

/// The MARINER's set grown to 60 right-hand-side terms with monomials the 1965 list lacks
/// (degree 4, and 5 with du'), each a small value: the cost of a larger published set.
const AbkowitzModel& sixty_term_model() {
  static const AbkowitzModel model = [] {
    const AbkowitzModel& base = mariner_model();
    Coefficients c = base.coefficients();
    auto rhs_terms = [&] { return rhs_term_count(c); };
    const char* extra[] = {"XVVRR", "XVVVV", "XRRRR", "XVRD", "XVVDD", "XUDDDD", "XUVVRR", "YUDDD", "NUDDD", "YVVVRR",
                           "NVVVRR", "YVRRD", "NVRRD", "YVVVV", "NRRRR", "YUUVVV", "NUUVVV", "YRRRD", "NRRRD", "YUVRD",
                           "NUVRD", "XUUVV", "XUURR", "YUUD", "NUUD", "YVDDD", "NVDDD", "YRDDD", "NRDDD", "XUDD",
                           "XUVVDD", "XURRDD", "YUVVVV", "NUVVVV", "YURRRR", "NURRRR", "XVVVVU", "XDDDD"};
    for (const char* id : extra) {
      if (rhs_terms() >= 60) break;
      double& v = c.at(*parse_identifier(id).monomial);
      if (v == 0) v = 1e-5;
    }
    if (rhs_terms() < 60) throw std::logic_error("the 60-term benchmark set has fewer than 60 terms");
    return AbkowitzModel(c, base.length(), base.approach_speed(), base.scaling());
  }();
  return model;
}

/// A state in a 35 deg turn: every term of the expansion is non-zero.
StateVector turning_state() {
  StateVector x{};
  x[kU] = 5.5;
  x[kV] = -0.9;
  x[kR] = -0.012;
  x[kPsi] = 1.0;
  return x;
}

/// The report's standard set: turning parameters 5..40 deg both sides, the 35 deg
/// history, the 20/20 zig-zag and the full spiral (no 10/10, pull-outs, reverse spiral
/// or IMO: those came after 1965).
PredictionSpec standard_1965_only() {
  PredictionSpec spec = standard_1965_spec();
  spec.zigzags.resize(1);
  spec.pull_out_rudders.clear();
  spec.reverse_spiral.reset();
  spec.imo = false;
  return spec;
}

/// One right-hand side of `model` (AbkowitzModel, MmgModel or HullModel) per iteration, at
/// state `x` and rudder `delta` (default: the MARINER in a 35 deg turn).
template <class Model>
void time_rates(benchmark::State& state, const Model& model, StateVector x = turning_state(), double delta = 0.6) {
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    StateVector dx = model.rates(x, delta);
    benchmark::DoNotOptimize(dx);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_ModelRates(benchmark::State& state) { time_rates(state, mariner_model()); }
BENCHMARK(BM_ModelRates);

/// The same right-hand side through the HullModel facade the simulator calls (issue 13):
/// what the choice between the two hull models costs the Abkowitz one.
void BM_ModelRatesHullModel(benchmark::State& state) {
  static const HullModel model(mariner_model());
  time_rates(state, model);
}
BENCHMARK(BM_ModelRatesHullModel);

void BM_ModelRates60Terms(benchmark::State& state) {
  const AbkowitzModel& model = sixty_term_model();
  time_rates(state, model);
  state.counters["terms"] = static_cast<double>(rhs_term_count(model.coefficients()));
}
BENCHMARK(BM_ModelRates60Terms);

void BM_ClassicEulerStep(benchmark::State& state) {
  const AbkowitzModel& model = mariner_model();
  StateVector x = turning_state();
  const double delta = 0.6;
  const auto acceleration = [&](double u, double v, double r) { return model.accelerations(u, v, r, delta); };
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    StateVector next = classic_euler_step(x, 1.0, acceleration);
    benchmark::DoNotOptimize(next);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ClassicEulerStep);

void BM_Dopri5Step(benchmark::State& state) {
  // Steps of a steady 35 deg turn at the default tolerance (1e-9) and largest step (5 s):
  // each accepted step costs six RHS evaluations (FSAL) plus the error control.
  const AbkowitzModel& model = mariner_model();
  const DenseDopri5::System f = [&](const StateVector& x, StateVector& dxdt, double) { dxdt = model.rates(x, 0.6); };
  DenseDopri5 stepper(1e-9, 1e-9, 5.0);
  stepper.initialize(turning_state(), 0.0, 0.1);
  std::int64_t steps = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(stepper.do_step(f));
    if (++steps % 100000 == 0) {
      state.PauseTiming();
      stepper.initialize(turning_state(), 0.0, 0.1);
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Dopri5Step);

void BM_StandardSet(benchmark::State& state, bool classic) {
  const ShipData& ship = mariner_file().ship;
  const PredictionSpec spec = standard_1965_only();
  const PredictionOptions options = classic ? classic_1965_options() : PredictionOptions{};
  for (auto _ : state) {
    Prediction p = predict(ship, spec, options);
    benchmark::DoNotOptimize(p);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_StandardSet, classic, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StandardSet, adaptive, false)->Unit(benchmark::kMillisecond);

/// The classic 1965 spiral's history (34 000 samples), computed once.
const Trajectory& classic_spiral_history() {
  static const Prediction p = predict(mariner_file().ship, standard_1965_only(), classic_1965_options());
  return p.spiral->run.trajectory;
}

/// Formatting spiral.csv: ten numbers a row in their shortest round-trip form.
void BM_SpiralHistoryCsv(benchmark::State& state) {
  const Trajectory& history = classic_spiral_history();
  for (auto _ : state) {
    std::string text = history_csv(history);
    benchmark::DoNotOptimize(text);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(history.size()));  // rows
}
BENCHMARK(BM_SpiralHistoryCsv)->Unit(benchmark::kMillisecond);

/// Writing spiral.csv as the CLI does: rendered in pieces into a temporary file, then
/// renamed (OutputFiles).
void BM_WriteSpiralCsv(benchmark::State& state) {
  const Trajectory& history = classic_spiral_history();
  std::string dir = (std::filesystem::temp_directory_path() / "shipman-bench-XXXXXX").string();
  if (!::mkdtemp(dir.data())) {
    state.SkipWithError("mkdtemp failed");
    return;
  }
  const std::vector<std::pair<std::filesystem::path, PiecewiseContent>> files{
      {std::filesystem::path(dir) / "spiral.csv", history_csv_pieces(history)}};
  for (auto _ : state) {
    OutputFiles out;
    out.add(files);
    out.commit();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(history.size()));
  std::filesystem::remove_all(dir);
}
BENCHMARK(BM_WriteSpiralCsv)->Unit(benchmark::kMillisecond)->UseRealTime();

// ---------------------------------------------------------------------------------------
// (e) The MMG standard method: the KVLCC2 7 m model (data/ships/kvlcc2-model.toml).

const ShipFile& kvlcc2_file() {
  static const ShipFile file = load_ship_file(std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/kvlcc2-model.toml");
  return file;
}

const HullModel& kvlcc2_hull_model() {
  static const HullModel model = prediction_model(predict(kvlcc2_file().ship, PredictionSpec{}, PredictionOptions{}));
  return model;
}

/// The KVLCC2 model's state at the end of a 35 deg turn to port (u, v, r, psi of the
/// steady turn: every term of the hull, propeller and rudder forces non-zero, beta_P and
/// beta_R of one sign).
const StateVector& kvlcc2_turning_state() {
  static const StateVector x = [] {
    PredictionSpec spec;
    spec.turning_circle_rudders = {units::rad(35.0)};
    spec.imo = false;
    const Prediction p = predict(kvlcc2_file().ship, spec, PredictionOptions{});
    if (p.turning_circles.empty() || p.turning_circles[0].run.trajectory.empty())
      throw std::logic_error("the KVLCC2 35 deg turn did not run");
    return p.turning_circles[0].run.trajectory.back().x.vector();
  }();
  return x;
}

/// One MMG right-hand side, MmgModel::rates: hull, propeller (wake, K_T) and rudder (inflow,
/// normal force) forces, the midship mass matrix, the pose rates.
void BM_MmgRates(benchmark::State& state) {
  time_rates(state, *kvlcc2_hull_model().get_if<MmgModel>(), kvlcc2_turning_state(), units::rad(35.0));
}
BENCHMARK(BM_MmgRates);

/// The same through the HullModel facade, as the simulator calls it.
void BM_MmgRatesHullModel(benchmark::State& state) {
  time_rates(state, kvlcc2_hull_model(), kvlcc2_turning_state(), units::rad(35.0));
}
BENCHMARK(BM_MmgRatesHullModel);

/// The KVLCC2 model's maneuvers as its file lists them (predict of the file).
void BM_StandardSetKvlcc2(benchmark::State& state, bool classic) {
  const ShipFile& file = kvlcc2_file();
  const PredictionOptions options = classic ? classic_1965_options() : PredictionOptions{};
  for (auto _ : state) {
    Prediction p = predict(file.ship, file.maneuvers, options);
    benchmark::DoNotOptimize(p);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK_CAPTURE(BM_StandardSetKvlcc2, classic, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StandardSetKvlcc2, adaptive, false)->Unit(benchmark::kMillisecond);

}  // namespace
