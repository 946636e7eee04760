#include "io/toml_text.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>

namespace shipman::toml_text {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string suggestion(std::string_view key, const std::vector<std::string>& known) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(3, key.size() / 3) + 1;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(key, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best.empty() ? std::string() : fmt::format(" (did you mean \"{}\"?)", best);
}

std::string type_name(const toml::node& n) {
  if (n.is_string()) return fmt::format("the string \"{}\"", n.value<std::string>().value_or(""));
  if (n.is_integer()) return fmt::format("the integer {}", n.value<int64_t>().value_or(0));
  if (n.is_floating_point()) return fmt::format("the number {}", n.value<double>().value_or(0));
  if (n.is_boolean()) return n.value<bool>().value_or(false) ? "true" : "false";
  if (n.is_array()) return "an array";
  if (n.is_table()) return "a table";
  return "a date or time";
}

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

}  // namespace shipman::toml_text
