#include "shipman/study/study_work.hpp"

#include <algorithm>
#include <thread>

#include "shipman/work_estimate.hpp"

namespace shipman {

namespace {
constexpr double kSummaryBytesPerCase = 2000;  // summary.csv and study.json rows
}  // namespace

StudyWork estimate_study_work(const Study& study, const StudyRunOptions& options) {
  StudyWork w;
  const std::size_t shards = std::max(1u, options.shard_count);
  double kept = 0;
  for (const StudyCase& c : study.cases) {
    if (c.index % shards != options.shard_index || !c.invalid.empty()) continue;
    const WorkEstimate e = estimate_work(c.spec, c.options, linear_turn_rate(c.ship));
    ++w.cases;
    w.simulated_time += e.simulated_time;
    w.output_bytes += study.output.histories ? e.results_json_bytes : e.results_json_without_histories_bytes;
    if (options.keep_predictions) kept += e.samples * static_cast<double>(sizeof(Sample));
    if (e.memory_bytes > w.largest_case_memory) {
      w.largest_case_memory = e.memory_bytes;
      w.largest_case = c.name;
    }
  }
  const unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  w.memory_bytes = w.largest_case_memory * static_cast<double>(std::min<std::size_t>(jobs, std::max<std::size_t>(w.cases, 1))) + kept;
  w.output_bytes += kSummaryBytesPerCase * static_cast<double>(study.cases.size());
  return w;
}

StudyWork estimate_study_work(const StudyCase& first, std::size_t total_cases, const StudyOutputSettings& output,
                              const StudyRunOptions& options) {
  StudyWork w;
  const std::size_t shards = std::max(1u, options.shard_count);
  const std::size_t in_shard = total_cases / shards + (options.shard_index < total_cases % shards ? 1 : 0);
  const WorkEstimate e = estimate_work(first.spec, first.options, linear_turn_rate(first.ship));
  const double n = static_cast<double>(in_shard);
  w.cases = in_shard;
  w.simulated_time = n * e.simulated_time;
  w.output_bytes = n * (output.histories ? e.results_json_bytes : e.results_json_without_histories_bytes);
  w.largest_case = first.name;
  w.largest_case_memory = e.memory_bytes;
  const unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  const double kept = options.keep_predictions ? n * e.samples * static_cast<double>(sizeof(Sample)) : 0;
  w.memory_bytes =
      e.memory_bytes * static_cast<double>(std::min<std::size_t>(jobs, std::max<std::size_t>(in_shard, 1))) + kept;
  w.output_bytes += kSummaryBytesPerCase * static_cast<double>(total_cases);
  return w;
}

}  // namespace shipman
