// Running the cases of a study on a pool of threads.
//
// predict() keeps no state between calls (no statics, the model is const, each run makes
// its own simulator), so cases run concurrently with nothing shared but the read-only
// Study and one result slot per case.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <fmt/format.h>
#include <mutex>
#include <thread>

#include "shipman/core/atomic_file.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/io/results_json.hpp"
#include "shipman/pipeline.hpp"
#include "shipman/study/results.hpp"
#include "study_text.hpp"

namespace shipman {
namespace {

std::string case_directory(const StudyCase& c) {
  return fmt::format("cases/{:04}_{}", c.index, study_text::file_safe(c.name));
}

/// The case's ship file as the study's loader read it (the base file with the case's values
/// set, study_cases.cpp): its warnings, no key lines (they would be those of the table as
/// printed for the loader) and no SHA-256 of its own.
ShipFile case_file(const StudyCase& c) {
  ShipFile file;
  file.ship = c.ship;
  file.warnings = c.warnings;
  return file;
}

CaseResult run_case(const Study& study, const StudyCase& c, const StudyRunOptions& options) {
  CaseResult r;
  r.index = c.index;
  r.name = c.name;
  r.role = c.role;
  r.inputs = c.inputs;
  if (!c.invalid.empty()) {
    r.status = "invalid";
    r.message = c.invalid;
    return r;
  }
  Prediction p;
  try {
    p = predict_ship_file(case_file(c), study.base_file, c.spec, c.options);
  } catch (const InputError& e) {
    r.status = "failed";
    r.message = e.what();
    return r;
  } catch (const std::exception& e) {
    r.status = "failed";
    r.message = std::string("internal error (please report): ") + e.what();
    return r;
  }
  if (const auto failures = failed_runs(p); !failures.empty()) {
    r.status = "failed";
    r.message = fmt::format("{} maneuver{} failed; first: {} failed: {}", failures.size(),
                            failures.size() == 1 ? "" : "s", failures.front().maneuver,
                            failures.front().result->message);
  } else {
    r.status = "ok";
  }
  r.metrics = case_metrics(p);
  if (!options.output_dir.empty()) {
    auto json = results_json(p);
    if (!study.output.histories) {
      for (const char* list : {"turning_circles", "zigzags"})
        if (json.contains(list))
          for (auto& item : json[list]) item.erase("history");
    }
    nlohmann::ordered_json head;
    head["study"] = study.title;
    head["index"] = c.index;
    head["name"] = c.name;
    head["role"] = case_role_name(c.role);
    head["status"] = r.status;
    if (!r.message.empty()) head["message"] = r.message;
    nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
    for (const auto& in : c.inputs) {
      nlohmann::ordered_json i;
      i["key"] = in.key;
      i["text"] = in.text;
      if (in.value) i["value"] = *in.value;
      if (!in.unit.empty()) i["unit"] = in.unit;
      inputs.push_back(std::move(i));
    }
    head["inputs"] = std::move(inputs);
    json["study_case"] = std::move(head);
    r.results_file = case_directory(c) + "/results.json";
    const auto path = options.output_dir / r.results_file;
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) throw OutputError(fmt::format("cannot create {}: {}", path.parent_path().string(), ec.message()));
    write_file_atomically(path, json.dump(1) + "\n");
  }
  if (options.keep_predictions) r.prediction = std::make_shared<const Prediction>(std::move(p));
  return r;
}

}  // namespace

StudyResults run_study(const Study& study, const StudyRunOptions& options) {
  StudyResults out;
  out.title = study.title;
  out.description = study.description;
  out.file = study.file;
  out.base_file = study.base_file;
  out.ship_title = study.ship_title;
  out.kind = study.kind;
  out.fingerprint = study.fingerprint;
  out.provenance = current_provenance();
  out.provenance.input_file = study.file;
  out.provenance.input_sha256 = study.file_sha256;
  out.base_sha256 = study.base_sha256;
  out.display = study.display;
  out.length = study.length;
  out.approach_speed = study.approach_speed;
  out.coefficient_scale = study.coefficient_scale;
  out.seed = study.seed;
  out.sample_count = study.sample_count;
  out.sampling = study.sampling;
  out.histograms = study.output.histograms;
  out.overlay_limit = study.output.overlay_limit;
  out.total_cases = study.cases.size();
  const unsigned count = std::max(1u, options.shard_count);
  if (options.shard_index >= count)
    throw InputError({{"", 0, "--shard", fmt::format("shard {} of {}: the index must be below the count", options.shard_index, count)}});
  out.shard_index = options.shard_index;
  out.shard_count = count;

  if (!options.output_dir.empty()) {  // fail before any case runs
    std::error_code ec;
    std::filesystem::create_directories(options.output_dir / "cases", ec);
    if (ec)
      throw OutputError(fmt::format("cannot create output directory {}: {}", (options.output_dir / "cases").string(), ec.message()));
  }
  std::vector<const StudyCase*> mine;
  for (const auto& c : study.cases)
    if (c.index % count == options.shard_index) mine.push_back(&c);
  std::vector<CaseResult> results(mine.size());

  unsigned jobs = options.jobs ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(1, mine.size())));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // progress and the first error
  std::exception_ptr error;
  StudyProgress progress;
  progress.total = mine.size();
  const auto start = std::chrono::steady_clock::now();

  auto work = [&] {
    while (!stop) {
      const std::size_t i = next++;
      if (i >= mine.size()) return;
      try {
        results[i] = run_case(study, *mine[i], options);
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        stop = true;
        return;
      }
      std::lock_guard lock(mutex);
      ++progress.done;
      if (results[i].status != "ok") ++progress.failed;
      progress.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      progress.last = &results[i];
      if (options.progress) options.progress(progress);
    }
  };
  if (jobs == 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    for (unsigned k = 0; k < jobs; ++k) pool.emplace_back(work);
  }  // the jthreads join here
  if (error) std::rethrow_exception(error);
  out.cases = std::move(results);
  return out;
}

}  // namespace shipman
