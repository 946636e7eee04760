#pragma once
// Reading TOML input files (ship files, study files): the helpers both loaders use to
// read typed values and collect every problem of a file with its line and key: Problems,
// check_keys, get_string/get_number (plain lookups) and Section (a table whose every key
// is typed, remembered and checked for misspellings). Private to the library.

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <vector>

#include "io/toml_text.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"

namespace shipman::toml_reader {

using toml_text::line_of;
using toml_text::suggestion;
using toml_text::type_name;
using units::Dimension;

/// Collects the problems and warnings of one file, each with its line and key, and where
/// each key read was (for the problems found later, by the library's checks).
class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}
  void add(int line, std::string key, std::string message) {
    list_.push_back({file_, line, std::move(key), std::move(message)});
  }
  void add(InputProblem p) { list_.push_back(std::move(p)); }
  /// A warning, formatted "FILE:LINE: KEY: MESSAGE".
  void warn(int line, const std::string& key, const std::string& message) {
    warnings_.push_back(format_problem({file_, line, key, message}));
  }
  bool any() const { return !list_.empty(); }
  void throw_if_any() const {
    if (!list_.empty()) throw InputError(list_);
  }
  const std::string& file() const { return file_; }
  const std::vector<InputProblem>& list() const { return list_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  std::map<std::string, int> key_lines;        ///< line of every key and table read
  std::map<std::string, std::string> written;  ///< quantities as typed ("-528.0 ft"), by key

 private:
  std::string file_;
  std::vector<InputProblem> list_;
  std::vector<std::string> warnings_;
};

/// Reports every key of `table` not in `known`, with the nearest known key.
void check_keys(Problems& P, const toml::table& table, const std::string& prefix,
                const std::vector<std::string>& known);

/// `prefix.key` as a string; a missing required key is reported at `table_line`.
std::optional<std::string> get_string(Problems& P, const toml::table& t, const std::string& prefix,
                                      std::string_view key, bool required, int table_line);

/// `prefix.key` as a finite number; a missing required key is reported at `table_line`.
std::optional<double> get_number(Problems& P, const toml::table& t, const std::string& prefix,
                                 std::string_view key, bool required, int table_line);

/// Reads the keys of one table, remembering which were asked for, so that `finish`
/// reports every other key as unknown (with the nearest known key).
class Section {
 public:
  Section(Problems& d, const toml::table* table, std::string name, int line)
      : d_(d), table_(table), name_(std::move(name)), line_(line) {
    if (table_ && !name_.empty()) d_.key_lines[name_] = line_;
  }

  bool present() const { return table_ != nullptr; }
  int line() const { return line_; }
  /// The line of key `k` when it is in the file, else the section's line.
  int key_line(std::string_view k) const {
    const auto it = d_.key_lines.find(key(k));
    return it == d_.key_lines.end() ? line_ : it->second;
  }
  std::string key(std::string_view k) const { return name_.empty() ? std::string(k) : name_ + "." + std::string(k); }

  const toml::node* node(std::string_view k, bool required, std::string_view expected) {
    known_.emplace_back(k);
    const toml::node* n = table_ ? table_->get(k) : nullptr;
    if (n) d_.key_lines[key(k)] = line_of(*n);
    if (!n && required)
      d_.add(line_, key(k), fmt::format("missing; expected {}", expected));
    return n;
  }

  std::optional<double> number(std::string_view k, bool required, std::string_view expected = "a number") {
    const toml::node* n = node(k, required, expected);
    if (!n) return std::nullopt;
    if (!n->is_number()) {
      d_.add(line_of(*n), key(k), fmt::format("expected {}, found {}", expected, type_name(*n)));
      return std::nullopt;
    }
    const double v = n->value<double>().value();
    if (!std::isfinite(v)) {
      d_.add(line_of(*n), key(k), fmt::format("expected a finite number, found {}", v));
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> string(std::string_view k, bool required, std::string_view expected = "a string") {
    const toml::node* n = node(k, required, expected);
    if (!n) return std::nullopt;
    if (!n->is_string()) {
      d_.add(line_of(*n), key(k), fmt::format("expected {}, found {}", expected, type_name(*n)));
      return std::nullopt;
    }
    return n->value<std::string>();
  }

  std::optional<bool> boolean(std::string_view k, bool required) {
    const toml::node* n = node(k, required, "true or false");
    if (!n) return std::nullopt;
    if (!n->is_boolean()) {
      d_.add(line_of(*n), key(k), fmt::format("expected true or false, found {}", type_name(*n)));
      return std::nullopt;
    }
    return n->value<bool>();
  }

  /// One of `choices`.
  std::optional<std::string> choice(std::string_view k, bool required, const std::vector<std::string>& choices) {
    std::string expected = "one of";
    for (const auto& c : choices) expected += " \"" + c + "\"";
    const auto s = string(k, required, expected);
    if (!s) return std::nullopt;
    if (std::find(choices.begin(), choices.end(), *s) == choices.end()) {
      d_.add(line_of(*table_->get(k)), key(k),
               fmt::format("expected {}, found \"{}\"{}", expected, *s, suggestion(*s, choices)));
      return std::nullopt;
    }
    return s;
  }

  /// A quantity written as "VALUE UNIT", e.g. "528.0 ft"; returned in SI.
  std::optional<double> quantity(std::string_view k, Dimension dim, bool required) {
    const std::string expected =
        fmt::format("{} {} written as \"VALUE UNIT\" with UNIT one of {}",
                    units::dimension_name(dim)[0] == 'a' ? "an" : "a", units::dimension_name(dim),
                    units::known_units(dim));
    const toml::node* n = node(k, required, expected);
    if (!n) return std::nullopt;
    if (!n->is_string()) {
      d_.add(line_of(*n), key(k),
               fmt::format("expected {}, found {}{}", expected, type_name(*n),
                           n->is_number() ? " (the unit is missing)" : ""));
      return std::nullopt;
    }
    const std::string text = *n->value<std::string>();
    raw_[std::string(k)] = text;
    d_.written[key(k)] = text;
    std::istringstream in(text);
    double value = 0;
    std::string unit, rest;
    if (!(in >> value)) {
      d_.add(line_of(*n), key(k), fmt::format("expected {}, found \"{}\" (no number)", expected, text));
      return std::nullopt;
    }
    in >> unit >> rest;
    if (!std::isfinite(value)) {
      d_.add(line_of(*n), key(k), fmt::format("expected a finite value, found \"{}\"", text));
      return std::nullopt;
    }
    if (unit.empty() || !rest.empty()) {
      d_.add(line_of(*n), key(k),
               fmt::format("expected {}, found \"{}\"{}", expected, text, unit.empty() ? " (the unit is missing)" : ""));
      return std::nullopt;
    }
    const auto factor = units::to_si(dim, unit);
    if (!factor) {
      d_.add(line_of(*n), key(k),
               fmt::format("unknown {} unit \"{}\"; expected one of {}", units::dimension_name(dim), unit,
                           units::known_units(dim)));
      return std::nullopt;
    }
    return value * *factor;
  }

  /// An array of finite numbers.
  std::optional<std::vector<double>> numbers(std::string_view k, bool required) {
    const toml::node* n = node(k, required, "an array of numbers");
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a) {
      d_.add(line_of(*n), key(k), fmt::format("expected an array of numbers, found {}", type_name(*n)));
      return std::nullopt;
    }
    std::vector<double> out;
    bool good = true;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const auto v = e.value<double>();
      if (!e.is_number() || !v || !std::isfinite(*v)) {
        d_.add(line_of(e), fmt::format("{}[{}]", key(k), i),
                 fmt::format("expected a finite number, found {}", type_name(e)));
        good = false;
        continue;
      }
      out.push_back(*v);
    }
    if (!good) return std::nullopt;
    return out;
  }

  /// Reports the keys of the table that nobody asked for.
  void finish() {
    if (table_) check_keys(d_, *table_, name_, known_);
  }

  /// Marks `k` as known without reading it (read elsewhere).
  void allow(std::string_view k) { known_.emplace_back(k); }
  /// The text of a quantity as written in the file ("-528.0 ft"), for messages.
  std::string raw(std::string_view k) const {
    auto it = raw_.find(std::string(k));
    return it == raw_.end() ? std::string() : it->second;
  }

 private:
  Problems& d_;
  const toml::table* table_;
  std::string name_;
  int line_;
  std::vector<std::string> known_;
  std::map<std::string, std::string> raw_;
};

/// The table `name` of `root` as a Section of `parent` (which then knows the key);
/// a missing required table is reported.
inline Section section(Problems& d, Section& parent, const toml::table& root, std::string_view name,
                bool required) {
  parent.allow(name);
  const toml::node* n = root.get(name);
  if (!n) {
    if (required) d.add(0, std::string(name), "missing section [" + std::string(name) + "]");
    return Section(d, nullptr, std::string(name), 0);
  }
  if (!n->is_table()) {
    d.add(line_of(*n), std::string(name), fmt::format("expected a table [{}], found {}", name, type_name(*n)));
    return Section(d, nullptr, std::string(name), line_of(*n));
  }
  return Section(d, n->as_table(), std::string(name), line_of(*n));
}

}  // namespace shipman::toml_reader
