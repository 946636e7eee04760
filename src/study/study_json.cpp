// study.json (docs/study.md sections 5 and 8): the results of a study, a shard or a merge as
// JSON, read back, and the merge of shards.

#include <algorithm>
#include <fmt/format.h>
#include <map>

#include "shipman/core/errors.hpp"
#include "shipman/io/names.hpp"
#include "shipman/study/results.hpp"

namespace shipman {

nlohmann::ordered_json study_json(const StudyResults& r) {
  nlohmann::ordered_json j;
  j["shipman_study_version"] = 1;
  {
    const Provenance& v = r.provenance;
    auto text = [](const std::string& s) { return s.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(s); };
    nlohmann::ordered_json o;
    o["shipman_version"] = v.shipman_version;
    o["date_utc"] = v.date_utc;
    o["study_file"] = text(v.input_file);
    o["study_file_sha256"] = text(v.input_sha256);
    o["base_file_sha256"] = text(r.base_sha256);
    o["command_line"] = text(v.command_line);
    j["provenance"] = o;
  }
  j["title"] = r.title;
  j["description"] = r.description;
  j["study_file"] = r.file;
  j["base_file"] = r.base_file;
  j["ship_title"] = r.ship_title;
  j["kind"] = r.kind;
  j["fingerprint"] = r.fingerprint;
  j["report_units"] = name_of(r.display);
  j["length_m"] = r.length;
  j["approach_speed_m_s"] = r.approach_speed;
  j["coefficient_scale"] = r.coefficient_scale;
  j["seed"] = r.seed ? nlohmann::ordered_json(*r.seed) : nlohmann::ordered_json();
  j["sample_count"] = r.sample_count;
  j["sampling"] = r.sampling;
  j["histograms"] = r.histograms;
  j["overlay_limit"] = r.overlay_limit;
  j["total_cases"] = r.total_cases;
  j["shard"] = {{"index", r.shard_index}, {"count", r.shard_count}};
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const auto& c : r.cases) {
    nlohmann::ordered_json cj;
    cj["index"] = c.index;
    cj["name"] = c.name;
    cj["role"] = case_role_name(c.role);
    cj["status"] = c.status;
    cj["message"] = c.message;
    nlohmann::ordered_json inputs = nlohmann::ordered_json::array();
    for (const auto& in : c.inputs) {
      nlohmann::ordered_json i;
      i["key"] = in.key;
      i["text"] = in.text;
      i["value"] = in.value ? nlohmann::ordered_json(*in.value) : nlohmann::ordered_json();
      i["unit"] = in.unit;
      inputs.push_back(std::move(i));
    }
    cj["inputs"] = std::move(inputs);
    nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
    for (const auto& [name, v] : c.metrics) metrics[name] = v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
    cj["metrics"] = std::move(metrics);
    cj["results_file"] = c.results_file;
    cases.push_back(std::move(cj));
  }
  j["cases"] = std::move(cases);
  return j;
}

StudyResults study_results_from_json(const nlohmann::ordered_json& j, const std::string& source) {
  auto bad = [&](const std::string& why) {
    return InputError({{source, 0, "", "not a shipman study.json: " + why}});
  };
  if (!j.is_object() || !j.contains("shipman_study_version")) throw bad("no shipman_study_version");
  if (j["shipman_study_version"] != 1) throw bad(fmt::format("version {} (this shipman reads 1)", j["shipman_study_version"].dump()));
  try {
    StudyResults r;
    r.title = j.at("title").get<std::string>();
    r.description = j.at("description").get<std::string>();
    r.file = j.at("study_file").get<std::string>();
    r.base_file = j.at("base_file").get<std::string>();
    r.ship_title = j.at("ship_title").get<std::string>();
    r.kind = j.at("kind").get<std::string>();
    r.fingerprint = j.at("fingerprint").get<std::string>();
    if (j.contains("provenance")) {  // absent from the study.json of shipman before 0.1.0's provenance
      const auto& v = j.at("provenance");
      auto text = [&](const char* key) { return v.at(key).is_null() ? std::string() : v.at(key).get<std::string>(); };
      r.provenance.shipman_version = text("shipman_version");
      r.provenance.date_utc = text("date_utc");
      r.provenance.input_file = text("study_file");
      r.provenance.input_sha256 = text("study_file_sha256");
      r.base_sha256 = text("base_file_sha256");
      r.provenance.command_line = text("command_line");
    }
    r.display = parse_name<DisplayUnits>(j.at("report_units").get<std::string>()).value_or(DisplayUnits{});
    r.length = j.at("length_m").get<double>();
    r.approach_speed = j.at("approach_speed_m_s").get<double>();
    r.coefficient_scale = j.value("coefficient_scale", 1.0);
    if (!j.at("seed").is_null()) r.seed = j.at("seed").get<std::uint64_t>();
    r.sample_count = j.at("sample_count").get<std::size_t>();
    r.sampling = j.at("sampling").get<std::vector<std::string>>();
    r.histograms = j.at("histograms").get<std::vector<std::string>>();
    r.overlay_limit = j.value("overlay_limit", r.overlay_limit);
    r.total_cases = j.at("total_cases").get<std::size_t>();
    r.shard_index = j.at("shard").at("index").get<unsigned>();
    r.shard_count = j.at("shard").at("count").get<unsigned>();
    for (const auto& cj : j.at("cases")) {
      CaseResult c;
      c.index = cj.at("index").get<std::size_t>();
      c.name = cj.at("name").get<std::string>();
      const std::string role = cj.at("role").get<std::string>();
      const auto known = parse_name<CaseRole>(role);
      if (!known) throw bad(fmt::format("unknown case role \"{}\"", role));
      c.role = *known;
      c.status = cj.at("status").get<std::string>();
      c.message = cj.at("message").get<std::string>();
      for (const auto& ij : cj.at("inputs")) {
        StudyInput in;
        in.key = ij.at("key").get<std::string>();
        in.text = ij.at("text").get<std::string>();
        if (!ij.at("value").is_null()) in.value = ij.at("value").get<double>();
        in.unit = ij.at("unit").get<std::string>();
        c.inputs.push_back(std::move(in));
      }
      for (const auto& [name, v] : cj.at("metrics").items())
        c.metrics.emplace_back(name, v.is_null() ? std::nullopt : std::optional<double>(v.get<double>()));
      c.results_file = cj.at("results_file").get<std::string>();
      r.cases.push_back(std::move(c));
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw bad(e.what());
  }
}

StudyResults merge_study_results(const std::vector<std::pair<std::string, StudyResults>>& shards) {
  if (shards.empty()) throw InputError({{"", 0, "", "nothing to merge"}});
  const StudyResults& first = shards.front().second;
  std::vector<InputProblem> problems;
  StudyResults out = first;
  out.cases.clear();
  // The merge is this run: its version, date and command line; the study file and its
  // SHA-256 are the shards' (the same study, by the fingerprint).
  out.provenance = current_provenance();
  out.provenance.input_file = first.provenance.input_file;
  out.provenance.input_sha256 = first.provenance.input_sha256;
  out.shard_index = 0;
  out.shard_count = 1;
  std::map<std::size_t, std::string> seen;  // index -> source
  for (const auto& [source, s] : shards) {
    if (s.fingerprint != first.fingerprint || s.total_cases != first.total_cases)
      problems.push_back({source, 0, "fingerprint",
                          fmt::format("not the same study as {} (study \"{}\", fingerprint {}, {} cases; there \"{}\", {}, {} cases): "
                                      "shards must come from the same study file and base ship file",
                                      shards.front().first, s.title, s.fingerprint, s.total_cases, first.title, first.fingerprint,
                                      first.total_cases)});
    for (const auto& c : s.cases) {
      if (auto [it, fresh] = seen.emplace(c.index, source); !fresh) {
        problems.push_back({source, 0, fmt::format("cases[{}]", c.index),
                            fmt::format("case {} (\"{}\") is also in {}: merge each shard once", c.index, c.name, it->second)});
        continue;
      }
      out.cases.push_back(c);
    }
  }
  if (problems.empty() && out.cases.size() != first.total_cases) {
    std::string missing;
    std::size_t n = 0;
    for (std::size_t i = 0; i < first.total_cases; ++i)
      if (!seen.count(i)) {
        if (++n <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
      }
    if (n > 10) missing += fmt::format(" and {} more", n - 10);
    problems.push_back({shards.front().first, 0, "cases",
                        fmt::format("{} of the study's {} cases are missing ({}); merge the outputs of every shard "
                                    "(--shard I/N for I = 0 .. N-1)",
                                    n, first.total_cases, missing)});
  }
  if (!problems.empty()) throw InputError(problems);
  std::sort(out.cases.begin(), out.cases.end(), [](const CaseResult& a, const CaseResult& b) { return a.index < b.index; });
  return out;
}

}  // namespace shipman
