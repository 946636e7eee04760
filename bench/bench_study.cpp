// Throughput of studies (issue 4): the bundled 1000-sample Monte-Carlo of the MARINER
// (35 deg turns both sides, the 20/20 zig-zag, and the IMO maneuvers) on 1 and 2 threads,
// the same without the IMO maneuvers, and the validation of the study file (building
// every case). Counter `cases_per_s` is the throughput in wall-clock time.
//
//   build/bench/shipman_bench --benchmark_filter=Study

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "shipman/study/results.hpp"
#include "shipman/study/study.hpp"

namespace {

const std::filesystem::path kExample = std::filesystem::path(SHIPMAN_SOURCE_DIR) / "examples" / "monte_carlo" / "study.toml";

std::string example_text() {
  std::ifstream in(kExample);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

shipman::Study example(bool imo) {
  std::string text = example_text();
  if (!imo) text = std::regex_replace(text, std::regex("imo = true"), "imo = false");
  return shipman::parse_study(text, kExample.string(), kExample.parent_path());
}

void run(benchmark::State& state, bool imo) {
  const shipman::Study study = example(imo);
  shipman::StudyRunOptions options;
  options.jobs = static_cast<unsigned>(state.range(0));
  std::size_t cases = 0;
  for (auto _ : state) {
    const auto results = shipman::run_study(study, options);
    cases += results.cases.size();
    benchmark::DoNotOptimize(results.cases.data());
  }
  state.counters["cases_per_s"] = benchmark::Counter(static_cast<double>(cases), benchmark::Counter::kIsRate);
  state.counters["cases"] = static_cast<double>(study.cases.size());
}

void BM_StudyMonteCarlo1000(benchmark::State& state) { run(state, true); }
void BM_StudyMonteCarlo1000NoImo(benchmark::State& state) { run(state, false); }

void BM_StudyLoadMonteCarlo1000(benchmark::State& state) {
  const std::string text = example_text();
  std::size_t cases = 0;
  for (auto _ : state) {
    const auto study = shipman::parse_study(text, kExample.string(), kExample.parent_path());
    cases += study.cases.size();
  }
  state.counters["cases_per_s"] = benchmark::Counter(static_cast<double>(cases), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_StudyMonteCarlo1000)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_StudyMonteCarlo1000NoImo)->Arg(1)->Arg(2)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_StudyLoadMonteCarlo1000)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
