#include "study_text.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>
#include <set>

namespace shipman::study_text {

std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string file_safe(std::string_view s, std::size_t max_length) {
  std::string out;
  for (unsigned char c : s) {
    if (out.size() >= max_length) break;
    out += std::isalnum(c) || c == '-' || c == '_' || c == '.' || c == '+' || c == '=' ? static_cast<char>(c) : '_';
  }
  return out;
}

namespace {
bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

Display display_of(const std::string& metric, const DisplayUnits& units) {
  if (metric == "stability_C") return {1e5, "e-5"};
  if (ends_with(metric, "_m")) {
    const DisplayUnit& length = display_units(units).length;
    return {1 / length.si, std::string(length.name)};
  }
  if (ends_with(metric, "_deg_s")) return {1, "deg/s"};
  if (ends_with(metric, "_deg")) return {1, "deg"};
  if (ends_with(metric, "_kn")) return {1, std::string(display_units(units).speed.name)};
  if (ends_with(metric, "_rpm")) return {1, "rpm"};
  if (ends_with(metric, "_s")) return {1, "s"};
  if (ends_with(metric, "_L")) return {1, "L"};  // ship lengths
  return {1, ""};
}

bool ends_with(std::string_view s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string number(double v) { return fmt::format("{}", v); }
std::string number(const std::optional<double>& v) { return v ? number(*v) : std::string(); }

Columns columns(const StudyResults& r) {
  Columns c;
  std::set<std::string> in_seen, m_seen;
  for (const auto& cs : r.cases) {
    for (const auto& i : cs.inputs)
      if (in_seen.insert(i.key).second) c.inputs.push_back(i.key);
    for (const auto& [name, v] : cs.metrics)
      if (m_seen.insert(name).second) c.metrics.push_back(name);
  }
  return c;
}

const std::optional<double>* find_metric(const CaseResult& c, const std::string& name) {
  for (const auto& m : c.metrics)
    if (m.first == name) return &m.second;
  return nullptr;
}

const StudyInput* find_input(const CaseResult& c, const std::string& key) {
  const StudyInput* found = nullptr;
  for (const auto& i : c.inputs)
    if (i.key == key) found = &i;  // the last one set wins, as in the case
  return found;
}

}  // namespace shipman::study_text
