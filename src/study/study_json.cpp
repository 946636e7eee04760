// study.json (docs/study.md sections 5 and 8): the results of a study, a shard or a merge as
// JSON, read back, and the merge of shards.

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <set>

#include "shipman/core/errors.hpp"
#include "shipman/io/names.hpp"
#include "shipman/study/results.hpp"
#include "study_text.hpp"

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

namespace {

// What a study.json may hold (docs/bad-input.md, "Shards"): a shard is untrusted input, so
// every count and string it controls is bounded before it is used.
constexpr std::size_t kMaxStudyCases = 1000000;  // the study loader's limit (docs/study.md section 9)
constexpr std::size_t kMaxShards = 100000;       // --shard's limit
constexpr std::size_t kMaxText = 65536;          // a name, key, title, path, ... [bytes]
constexpr std::size_t kMaxMessage = 1 << 20;     // a failed or invalid case's message [bytes]
constexpr std::size_t kMaxItems = 100000;        // inputs or metrics of a case, sampling lines, histograms

/// The reader of one study.json: `bad` names the file and the entry.
struct Reader {
  const std::string& source;
  InputError bad(const std::string& where, const std::string& why) const {
    return InputError({{source, 0, where, "not a shipman study.json: " + why}});
  }
  const nlohmann::ordered_json& at(const nlohmann::ordered_json& j, const std::string& where, const char* key) const {
    if (!j.is_object()) throw bad(where, fmt::format("expected an object, found {}", j.type_name()));
    const auto it = j.find(key);
    if (it == j.end()) throw bad(where, fmt::format("no \"{}\"", key));
    return *it;
  }
  std::string text(const nlohmann::ordered_json& j, const std::string& where, const char* key,
                   std::size_t limit = kMaxText) const {
    const auto& v = at(j, where, key);
    if (!v.is_string()) throw bad(dotted(where, key), fmt::format("expected a string, found {}", v.type_name()));
    const auto& s = v.get_ref<const std::string&>();
    if (s.size() > limit)
      throw bad(dotted(where, key), fmt::format("a string of {} bytes; at most {}", s.size(), limit));
    return s;
  }
  /// A whole number from 0 to `max` (not a fraction, not negative: 1.5 and -1 are refused).
  std::size_t whole(const nlohmann::ordered_json& j, const std::string& where, const char* key, std::size_t max) const {
    const auto& v = at(j, where, key);
    // (A parsed "2" is unsigned, an ordered_json(2) built in code signed.)
    const bool whole = v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
    if (!whole || v.get<std::uint64_t>() > max)
      throw bad(dotted(where, key), fmt::format("expected a whole number from 0 to {}, found {}", max, shown(v)));
    return static_cast<std::size_t>(v.get<std::uint64_t>());
  }
  /// A finite number, or null (empty) when `nullable`.
  std::optional<double> number(const nlohmann::ordered_json& v, const std::string& where, bool nullable) const {
    if (nullable && v.is_null()) return std::nullopt;
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw bad(where, fmt::format("expected a finite number{}, found {}", nullable ? " or null" : "", shown(v)));
    return v.get<double>();
  }
  const nlohmann::ordered_json& array(const nlohmann::ordered_json& j, const std::string& where, const char* key,
                                      std::size_t max) const {
    const auto& v = at(j, where, key);
    if (!v.is_array()) throw bad(dotted(where, key), fmt::format("expected an array, found {}", v.type_name()));
    if (v.size() > max) throw bad(dotted(where, key), fmt::format("{} entries; at most {}", v.size(), max));
    return v;
  }
  std::vector<std::string> texts(const nlohmann::ordered_json& j, const char* key) const {
    std::vector<std::string> out;
    const auto& a = array(j, "", key, kMaxItems);
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_string() || a[i].get_ref<const std::string&>().size() > kMaxText)
        throw bad(fmt::format("{}[{}]", key, i), fmt::format("expected a string of at most {} bytes", kMaxText));
      out.push_back(a[i].get<std::string>());
    }
    return out;
  }
  static std::string dotted(const std::string& where, const char* key) { return where.empty() ? key : where + "." + key; }
  static std::string clip(std::string s) { return s.size() > 40 ? s.substr(0, 40) + "..." : s; }
  /// A value as the message shows it: a scalar as written (clipped), else its type.
  static std::string shown(const nlohmann::ordered_json& v) {
    if (v.is_structured()) return v.type_name();
    return clip(v.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace));
  }
};

/// What a study's case of this index is, as far as study.json tells without the study
/// file: a Monte-Carlo study's case i is point i / (count + 1)'s nominal case (i % (count
/// + 1) == 0) or its sample i % (count + 1), named "[point: ]nominal" or "[point: ]sample
/// K"; a study without cases has the one case "base". Returns "" or what disagrees.
std::string identity_problem(const StudyResults& r, const CaseResult& c) {
  if (monte_carlo(r.kind)) {
    const std::size_t k = c.index % (r.sample_count + 1);
    const CaseRole role = k == 0 ? CaseRole::Nominal : CaseRole::Sample;
    const std::string suffix = k == 0 ? "nominal" : fmt::format("sample {}", k);
    const bool around = r.kind != "monte_carlo";
    const bool named = c.name.size() >= suffix.size() && c.name.compare(c.name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
                       (around ? c.name.size() > suffix.size() + 2 && c.name.compare(c.name.size() - suffix.size() - 2, 2, ": ") == 0
                               : c.name.size() == suffix.size());
    if (c.role != role || !named)
      return fmt::format("case {} of this Monte-Carlo study ({} samples per point) is the {} \"{}{}\" of role {}; found \"{}\" "
                         "of role {}",
                         c.index, r.sample_count, k == 0 ? "nominal case" : "sample", around ? "POINT: " : "", suffix,
                         case_role_name(role), c.name, case_role_name(c.role));
    return "";
  }
  // Without Monte-Carlo: the one case "base", a grid's points, or named cases (with a
  // grid: "NAME: POINT"), study_file.cpp's study_points.
  const CaseRole role = r.kind == "base" ? CaseRole::Base : r.kind == "grid" ? CaseRole::Grid : CaseRole::Named;
  if (c.role != role || (role == CaseRole::Base && c.name != "base"))
    return fmt::format("a study of kind \"{}\" has no case of role {} named \"{}\"", r.kind, case_role_name(c.role), c.name);
  return "";
}

}  // namespace

StudyResults study_results_from_json(const nlohmann::ordered_json& j, const std::string& source) {
  const Reader R{source};
  if (!j.is_object() || !j.contains("shipman_study_version")) throw R.bad("", "no shipman_study_version");
  if (j["shipman_study_version"] != 1)
    throw R.bad("", fmt::format("version {} (this shipman reads 1)", Reader::shown(j["shipman_study_version"])));
  StudyResults r;
  r.title = R.text(j, "", "title");
  r.description = R.text(j, "", "description");
  r.file = R.text(j, "", "study_file");
  r.base_file = R.text(j, "", "base_file");
  r.ship_title = R.text(j, "", "ship_title");
  r.kind = R.text(j, "", "kind");
  r.fingerprint = R.text(j, "", "fingerprint");
  if (r.kind != "base" && r.kind != "cases" && r.kind != "grid" && r.kind != "cases x grid" && r.kind != "monte_carlo" &&
      r.kind.rfind("monte_carlo x ", 0) != 0)
    throw R.bad("kind", fmt::format("unknown study kind \"{}\" (base, cases, grid, cases x grid, monte_carlo ...)",
                                    Reader::clip(r.kind)));
  if (j.contains("provenance")) {  // absent from the study.json of shipman before 0.1.0's provenance
    const auto& v = j.at("provenance");
    auto text = [&](const char* key) { return R.at(v, "provenance", key).is_null() ? std::string() : R.text(v, "provenance", key); };
    r.provenance.shipman_version = text("shipman_version");
    r.provenance.date_utc = text("date_utc");
    r.provenance.input_file = text("study_file");
    r.provenance.input_sha256 = text("study_file_sha256");
    r.base_sha256 = text("base_file_sha256");
    r.provenance.command_line = text("command_line");
  }
  r.display = parse_name<DisplayUnits>(R.text(j, "", "report_units")).value_or(DisplayUnits{});
  r.length = *R.number(R.at(j, "", "length_m"), "length_m", false);
  r.approach_speed = *R.number(R.at(j, "", "approach_speed_m_s"), "approach_speed_m_s", false);
  if (j.contains("coefficient_scale")) r.coefficient_scale = *R.number(j.at("coefficient_scale"), "coefficient_scale", false);
  if (!R.at(j, "", "seed").is_null()) r.seed = R.whole(j, "", "seed", std::numeric_limits<std::uint64_t>::max());
  r.sample_count = R.whole(j, "", "sample_count", kMaxStudyCases);
  r.sampling = R.texts(j, "sampling");
  r.histograms = R.texts(j, "histograms");
  if (j.contains("overlay_limit")) r.overlay_limit = R.whole(j, "", "overlay_limit", kMaxStudyCases);
  r.total_cases = R.whole(j, "", "total_cases", kMaxStudyCases);
  if (r.total_cases == 0) throw R.bad("total_cases", "expected a whole number from 1 to 1000000, found 0");
  if (monte_carlo(r.kind) && r.total_cases % (r.sample_count + 1) != 0)
    throw R.bad("total_cases", fmt::format("{} cases are not a whole number of points of {} samples and the nominal case",
                                           r.total_cases, r.sample_count));
  const auto& shard = R.at(j, "", "shard");
  r.shard_count = static_cast<unsigned>(R.whole(shard, "shard", "count", kMaxShards));
  if (r.shard_count == 0) throw R.bad("shard.count", "expected a whole number from 1 to 100000, found 0");
  r.shard_index = static_cast<unsigned>(R.whole(shard, "shard", "index", r.shard_count - 1));
  const auto& cases = R.array(j, "", "cases", r.total_cases);
  for (std::size_t n = 0; n < cases.size(); ++n) {
    const auto& cj = cases[n];
    const std::string where = fmt::format("cases[{}]", n);
    CaseResult c;
    c.index = R.whole(cj, where, "index", r.total_cases - 1);
    if (c.index % r.shard_count != r.shard_index)
      throw R.bad(where + ".index", fmt::format("case {} is not in shard {}/{} (whose cases have index % {} == {})", c.index,
                                                r.shard_index, r.shard_count, r.shard_count, r.shard_index));
    c.name = R.text(cj, where, "name");
    if (c.name.empty()) throw R.bad(where + ".name", "an empty case name");
    const std::string role = R.text(cj, where, "role");
    const auto known = parse_name<CaseRole>(role);
    if (!known) throw R.bad(where + ".role", fmt::format("unknown case role \"{}\"", Reader::clip(role)));
    c.role = *known;
    if (const std::string why = identity_problem(r, c); !why.empty()) throw R.bad(where, why);
    c.status = R.text(cj, where, "status");
    if (c.status != "ok" && c.status != "failed" && c.status != "invalid")
      throw R.bad(where + ".status", fmt::format("expected \"ok\", \"failed\" or \"invalid\", found \"{}\"", Reader::clip(c.status)));
    c.message = R.text(cj, where, "message", kMaxMessage);
    const auto& inputs = R.array(cj, where, "inputs", kMaxItems);
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const std::string w = fmt::format("{}.inputs[{}]", where, i);
      StudyInput in;
      in.key = R.text(inputs[i], w, "key");
      in.text = R.text(inputs[i], w, "text");
      in.value = R.number(R.at(inputs[i], w, "value"), w + ".value", true);
      in.unit = R.text(inputs[i], w, "unit");
      c.inputs.push_back(std::move(in));
    }
    const auto& metrics = R.at(cj, where, "metrics");
    if (!metrics.is_object() || metrics.size() > kMaxItems)
      throw R.bad(where + ".metrics", fmt::format("expected an object of at most {} metrics", kMaxItems));
    for (const auto& [name, v] : metrics.items()) {
      if (name.size() > kMaxText) throw R.bad(where + ".metrics", fmt::format("a name of {} bytes; at most {}", name.size(), kMaxText));
      c.metrics.emplace_back(name, R.number(v, where + ".metrics." + Reader::clip(name), true));
    }
    // What `shipman study` writes for this case, or nothing: never a path of the shard's
    // choosing (merge reads these files: "../../etc/passwd" must not get there).
    c.results_file = R.text(cj, where, "results_file");
    const std::string expected = fmt::format("cases/{:04}_{}/results.json", c.index, study_text::file_safe(c.name));
    if (!c.results_file.empty() && c.results_file != expected)
      throw R.bad(where + ".results_file",
                  fmt::format("expected \"{}\" (where `shipman study` writes case {} \"{}\") or \"\", found \"{}\"; a "
                              "merged study.json names the files of other directories: merge the shards themselves",
                              expected, c.index, Reader::clip(c.name), Reader::clip(c.results_file)));
    r.cases.push_back(std::move(c));
  }
  return r;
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
  std::size_t more = 0;  // problems past the 20 listed
  auto add = [&](InputProblem p) {
    if (problems.size() < 20) problems.push_back(std::move(p));
    else ++more;
  };
  std::map<std::size_t, std::string> seen;  // index -> source
  std::map<std::string, std::size_t> names;  // name -> index: a study's names are unique (docs/study.md section 3)
  std::map<std::size_t, std::pair<std::string, std::size_t>> points;  // Monte-Carlo point -> its cases' "POINT: ", an index
  for (const auto& [source, s] : shards) {
    if (s.fingerprint != first.fingerprint || s.total_cases != first.total_cases || s.kind != first.kind ||
        s.sample_count != first.sample_count || s.overlay_limit != first.overlay_limit)
      add({source, 0, "fingerprint",
                          fmt::format("not the same study as {} (study \"{}\", fingerprint {}, {} cases; there \"{}\", {}, {} cases): "
                                      "shards must come from the same study file and base ship file",
                                      shards.front().first, s.title, s.fingerprint, s.total_cases, first.title, first.fingerprint,
                                      first.total_cases)});
    for (const auto& c : s.cases) {
      if (auto [it, fresh] = seen.emplace(c.index, source); !fresh) {
        add({source, 0, fmt::format("cases[{}]", c.index),
                            fmt::format("case {} (\"{}\") is also in {}: merge each shard once", c.index, c.name, it->second)});
        continue;
      }
      if (auto [it, fresh] = names.emplace(c.name, c.index); !fresh)
        add({source, 0, fmt::format("cases[{}]", c.index),
                            fmt::format("case {} is named \"{}\" as case {}: a study's case names are unique", c.index,
                                        c.name, it->second)});
      if (monte_carlo(s.kind) && s.kind == first.kind && s.sample_count == first.sample_count) {
        // Every case of a point has the point's name before "nominal" or "sample K".
        const std::size_t k = c.index % (s.sample_count + 1);
        const std::size_t suffix = k == 0 ? 7 : fmt::format("sample {}", k).size();
        const std::string prefix = c.name.substr(0, c.name.size() - std::min(suffix, c.name.size()));
        const auto [it, fresh] = points.emplace(c.index / (s.sample_count + 1), std::make_pair(prefix, c.index));
        if (!fresh && it->second.first != prefix)
          add({source, 0, fmt::format("cases[{}]", c.index),
                              fmt::format("case {} \"{}\" is of the point of case {}, whose name starts \"{}\"", c.index,
                                          c.name, it->second.second, it->second.first)});
      }
      out.cases.push_back(c);
    }
  }
  if (more) problems.push_back({shards.front().first, 0, "", fmt::format("and {} more problems", more)});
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
