// Benchmarks of the crash stop (docs/stopping.md): the MARINER's whole stop against its
// 35 deg turning circle (the same ship, context and start: the baseline of the ratio in
// bench/README.md), and one evaluation of the stopping model's right-hand side against
// the Abkowitz one (BM_ModelRates in bench_engine.cpp).

#include <benchmark/benchmark.h>

#include <string>

#include "heap_tuning.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/maneuver/maneuvers.hpp"
#include "shipman/prediction.hpp"
#include "shipman/stopping/crash_stop.hpp"
#include "shipman/stopping/stopping_model.hpp"

namespace {

using namespace shipman;

const bool kHeapTuned = (back_heap_with_huge_pages(), true);

/// The MARINER (data/ships/mariner.toml, with its [stopping] table) as predict() sets it
/// up: the hull model with the fitted X coefficients and the straight approach course.
struct Mariner {
  ShipFile file = load_ship_file(std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/mariner.toml");
  Prediction prediction = predict(file.ship, PredictionSpec{}, PredictionOptions{});
  HullModel model = prediction_model(prediction);
  ManeuverContext context() const {
    ManeuverContext ctx;
    ctx.model = &model;
    ctx.gear = file.ship.steering;
    ctx.initial = prediction.initial_state;
    ctx.initial_rudder = prediction.initial_rudder;
    return ctx;
  }
};

const Mariner& mariner() {
  static const Mariner m;
  return m;
}

void BM_CrashStopMariner(benchmark::State& state) {
  const Mariner& m = mariner();
  const ManeuverContext ctx = m.context();
  std::size_t samples = 0;
  for (auto _ : state) {
    const CrashStopRun run = run_crash_stop(ctx, *m.file.ship.stopping);
    samples = run.trajectory.size();
    benchmark::DoNotOptimize(run.measures.track_reach);
  }
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_CrashStopMariner)->Unit(benchmark::kMillisecond);

/// The baseline: the 35 deg turning circle to 360 deg, adaptive, as predict() runs it.
void BM_TurningCircle35Mariner(benchmark::State& state) {
  const Mariner& m = mariner();
  const ManeuverContext ctx = m.context();
  const PredictionSpec spec;
  std::size_t samples = 0;
  for (auto _ : state) {
    const TurningRun run = run_turning_circle(ctx, units::rad(35.0), spec.turning_heading_change, spec.turning_time_limit);
    samples = run.trajectory.size();
    benchmark::DoNotOptimize(samples);
  }
  state.counters["samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_TurningCircle35Mariner)->Unit(benchmark::kMillisecond);

/// One right-hand side of the stopping model, halfway through the stop: 9 kn ahead with
/// the shaft turning astern (the second quadrant), drifting and turning a little.
void BM_StoppingModelRates(benchmark::State& state) {
  const Mariner& m = mariner();
  static const StoppingModel model(m.model, *m.file.ship.stopping);
  StoppingState x{};
  x[kStopU] = 9 * units::kKnot;
  x[kStopV] = -0.2;
  x[kStopR] = -0.002;
  x[kStopPsi] = 0.1;
  x[kStopN] = -0.5 * model.approach().revolutions;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    StoppingState dx = model.rates(60.0, x, 0.0, EnginePhase::Astern);
    benchmark::DoNotOptimize(dx);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StoppingModelRates);

}  // namespace
