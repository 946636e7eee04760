#include "io/toml_text.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>

#include "shipman/core/nearest_name.hpp"

namespace shipman::toml_text {

std::size_t edit_distance(std::string_view a, std::string_view b) { return shipman::edit_distance(a, b); }

std::string suggestion(std::string_view key, const std::vector<std::string>& known) { return did_you_mean(key, known); }

std::string type_name(const toml::node& n) {
  if (n.is_string()) return fmt::format("the string \"{}\"", n.value<std::string>().value_or(""));
  if (n.is_integer()) return fmt::format("the integer {}", n.value<int64_t>().value_or(0));
  if (n.is_floating_point()) return fmt::format("the number {}", n.value<double>().value_or(0));
  if (n.is_boolean()) return n.value<bool>().value_or(false) ? "true" : "false";
  if (n.is_array()) return "an array";
  if (n.is_table()) return "a table";
  return "a date or time";
}

std::string strip_location(const std::string& w, const std::string& file) {
  if (w.compare(0, file.size(), file) != 0) return w;
  std::size_t pos = file.size();
  if (pos < w.size() && w[pos] == ':') {
    ++pos;
    while (pos < w.size() && std::isdigit(static_cast<unsigned char>(w[pos]))) ++pos;
    if (pos < w.size() && w[pos] == ':') ++pos;
    if (pos < w.size() && w[pos] == ' ') ++pos;
  }
  return w.substr(pos);
}

int line_of(const toml::node& n) { return static_cast<int>(n.source().begin.line); }

}  // namespace shipman::toml_text
