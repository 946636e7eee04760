// Studies (shipman.run_study): a study file, or a study text the package writes from a list
// of overrides, loaded and run by the library (load_study_file / parse_study, run_study)
// on `jobs` threads with the GIL released. The summary is the library's summary.csv, the
// same text `shipman study` writes, which the package reads into a DataFrame.
// With a dask client, each task runs one shard (the cases with index % N == I, as
// `--shard I/N`) and returns its study.json text; study_shard_from_json reads each back and
// merge_study_shards merges them as `shipman merge` does (study_results_from_json,
// merge_study_results).

#include <string>
#include <utility>
#include <vector>

#include <pybind11/stl.h>

#include "binding.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/study/results.hpp"
#include "shipman/study/study.hpp"

namespace shipman::python {
namespace {

/// A study that ran: its results, and the base file's loader warnings.
struct StudyRun {
  StudyResults results;
  std::vector<std::string> warnings;
};

std::shared_ptr<StudyRun> run(Study study, unsigned jobs, bool keep_predictions, unsigned shard_index,
                              unsigned shard_count) {
  if (shard_count == 0 || shard_index >= shard_count)
    throw py::value_error("shard " + std::to_string(shard_index) + "/" + std::to_string(shard_count) +
                          ": expected I/N with 0 <= I < N");
  StudyRunOptions options;
  options.jobs = jobs;
  options.keep_predictions = keep_predictions;
  options.shard_index = shard_index;
  options.shard_count = shard_count;
  auto out = std::make_shared<StudyRun>();
  out->warnings = study.warnings;
  out->results = run_study(study, options);
  return out;
}

}  // namespace

void bind_study(py::module_& m) {
  py::class_<StudyRun, std::shared_ptr<StudyRun>>(m, "StudyRun", "The results of a study (StudyResults)")
      .def_property_readonly("title", [](const StudyRun& s) { return s.results.title; })
      .def_property_readonly("kind", [](const StudyRun& s) { return s.results.kind; })
      .def_property_readonly("warnings", [](const StudyRun& s) { return s.warnings; })
      .def_property_readonly("case_count", [](const StudyRun& s) { return s.results.cases.size(); })
      .def_property_readonly("complete", [](const StudyRun& s) { return s.results.complete(); },
                             "True when it holds every case of the study (not one shard of it)")
      .def("summary_csv", [](const StudyRun& s) { return summary_csv(s.results); }, "summary.csv")
      .def("statistics_csv", [](const StudyRun& s) { return statistics_csv(s.results); },
           "statistics.csv (Monte-Carlo; only the header otherwise)")
      .def("report", [](const StudyRun& s) { return study_report(s.results); }, "report.txt")
      .def("study_json", [](const StudyRun& s) { return study_json(s.results).dump(); }, "study.json (text)")
      .def("predictions",
           [](const StudyRun& s) {
             std::vector<std::shared_ptr<Prediction>> out;
             for (const CaseResult& c : s.results.cases)
               out.push_back(std::const_pointer_cast<Prediction>(c.prediction));
             return out;
           },
           "Each case's Prediction (None where not kept or the case did not run)");

  m.def(
      "run_study_file",
      [](const std::string& path, unsigned jobs, bool keep_predictions, unsigned shard_index, unsigned shard_count) {
        return run(load_study_file(path), jobs, keep_predictions, shard_index, shard_count);
      },
      py::arg("path"), py::arg("jobs") = 0, py::arg("keep_predictions") = false, py::arg("shard_index") = 0,
      py::arg("shard_count") = 1, py::call_guard<py::gil_scoped_release>(),
      "Loads and runs a study file (jobs 0: every core), or its shard I/N (the cases with index % N == I)");
  m.def(
      "run_study_text",
      [](const std::string& text, const std::string& name, const std::string& directory, unsigned jobs,
         bool keep_predictions, unsigned shard_index, unsigned shard_count) {
        return run(parse_study(text, name, directory), jobs, keep_predictions, shard_index, shard_count);
      },
      py::arg("text"), py::arg("name"), py::arg("directory"), py::arg("jobs") = 0, py::arg("keep_predictions") = false,
      py::arg("shard_index") = 0, py::arg("shard_count") = 1, py::call_guard<py::gil_scoped_release>(),
      "Loads a study from TOML text and runs it, or its shard I/N");
  py::class_<StudyResults, std::shared_ptr<StudyResults>>(m, "StudyShard",
                                                          "One shard's results, read back from its study.json")
      .def_property_readonly("case_count", [](const StudyResults& r) { return r.cases.size(); });
  m.def(
      "study_shard_from_json",
      [](const std::string& text, const std::string& source) {
        nlohmann::ordered_json json;
        try {
          json = nlohmann::ordered_json::parse(text);
        } catch (const nlohmann::json::exception& e) {
          throw InputError({{source, 0, "", std::string("not a study.json: ") + e.what()}});
        }
        return std::make_shared<StudyResults>(study_results_from_json(json, source));
      },
      py::arg("text"), py::arg("source"), py::call_guard<py::gil_scoped_release>(),
      "A shard's study.json text read back as `shipman merge` reads it (study_results_from_json)");
  m.def(
      "merge_study_shards",
      [](const std::vector<std::pair<std::string, std::shared_ptr<StudyResults>>>& shards,
         const std::vector<std::string>& warnings) {
        std::vector<std::pair<std::string, StudyResults>> results;
        results.reserve(shards.size());
        for (const auto& [source, shard] : shards) {
          if (!shard) throw py::value_error(source + ": no shard");
          results.emplace_back(source, std::move(*shard));  // consumed: the cases are not held twice
          *shard = StudyResults{};
        }
        auto out = std::make_shared<StudyRun>();
        out->warnings = warnings;
        out->results = merge_study_results(results);
        return out;
      },
      py::arg("shards"), py::arg("warnings") = std::vector<std::string>{}, py::call_guard<py::gil_scoped_release>(),
      "Merges (source, StudyShard) pairs as `shipman merge` does, consuming the shards; throws InputError when "
      "they are not every shard of one study exactly once");
}

}  // namespace shipman::python
