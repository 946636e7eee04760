#pragma once
/// The bounds of a study's work, memory and output before it runs (docs/study.md "Work
/// and memory bounds"), from estimate_work() of each case (shipman/work_estimate.hpp).

#include <cstddef>
#include <string>

#include "shipman/study/results.hpp"
#include "shipman/study/study.hpp"

namespace shipman {

struct StudyWork {
  std::size_t cases = 0;        ///< cases of the shard that run (invalid ones do not)
  double simulated_time = 0;    ///< at most, over those cases [s]
  double memory_bytes = 0;      ///< at most at once: `jobs` of the largest cases, and the kept predictions
  double output_bytes = 0;      ///< the cases' results.json and the summary, about
  std::string largest_case;     ///< the case whose histories could take the most memory
  double largest_case_memory = 0;
};

/// The bound of running `study` with `options` (its jobs, shard, and whether predictions
/// are kept for the overlay plots).
StudyWork estimate_study_work(const Study& study, const StudyRunOptions& options);

/// The same before the cases are built (StudyLoadObserver::first_case): every one of the
/// `total_cases` taken as `first`. The memory is a lower bound of the full estimate's
/// (the largest case is at least the first), so a study it refuses the full one refuses too.
StudyWork estimate_study_work(const StudyCase& first, std::size_t total_cases, const StudyOutputSettings& output,
                              const StudyRunOptions& options);

}  // namespace shipman
