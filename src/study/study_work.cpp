#include "shipman/study/study_work.hpp"

#include <algorithm>
#include <thread>

#include "shipman/work_estimate.hpp"

namespace shipman {

StudyWork estimate_study_work(const Study& study, const StudyRunOptions& options) {
  StudyWork w;
  const std::size_t shards = std::max(1u, options.shard_count);
  double kept = 0;
  for (const StudyCase& c : study.cases) {
    if (c.index % shards != options.shard_index || !c.invalid.empty()) continue;
    const WorkEstimate e = estimate_work(c.spec, c.options);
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
  constexpr double kSummaryBytesPerCase = 2000;  // summary.csv and study.json rows
  w.output_bytes += kSummaryBytesPerCase * static_cast<double>(study.cases.size());
  return w;
}

}  // namespace shipman
