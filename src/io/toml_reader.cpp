#include "io/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "io/toml_text.hpp"

namespace shipman::toml_reader {

using toml_text::line_of;
using toml_text::type_name;

void check_keys(Problems& P, const toml::table& table, const std::string& prefix,
                const std::vector<std::string>& known) {
  for (auto&& [k, n] : table) {
    if (std::find(known.begin(), known.end(), k.str()) != known.end()) continue;
    P.add(static_cast<int>(k.source().begin.line), prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str()),
          fmt::format("unknown key{}", toml_text::suggestion(k.str(), known)));
  }
}

std::optional<std::string> get_string(Problems& P, const toml::table& t, const std::string& prefix,
                                      std::string_view key, bool required, int table_line) {
  const toml::node* n = t.get(key);
  const std::string full = prefix + "." + std::string(key);
  if (!n) {
    if (required) P.add(table_line, full, "missing; expected a string");
    return std::nullopt;
  }
  if (!n->is_string()) {
    P.add(line_of(*n), full, fmt::format("expected a string, found {}", type_name(*n)));
    return std::nullopt;
  }
  return n->value<std::string>();
}

std::optional<double> get_number(Problems& P, const toml::table& t, const std::string& prefix,
                                 std::string_view key, bool required, int table_line) {
  const toml::node* n = t.get(key);
  const std::string full = prefix + "." + std::string(key);
  if (!n) {
    if (required) P.add(table_line, full, "missing; expected a number");
    return std::nullopt;
  }
  if (!n->is_number() || !std::isfinite(n->value<double>().value_or(NAN))) {
    P.add(line_of(*n), full, fmt::format("expected a finite number, found {}", type_name(*n)));
    return std::nullopt;
  }
  return n->value<double>();
}

}  // namespace shipman::toml_reader
