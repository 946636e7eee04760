#pragma once
// Reading TOML input files (ship files, study files): the helpers both loaders use to
// collect every problem of a file with its line and key. Private to the library.

#include <optional>
#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <vector>

#include "shipman/core/errors.hpp"

namespace shipman::toml_reader {

/// Collects the problems of one file, each with its line and key.
class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}
  void add(int line, std::string key, std::string message) {
    list_.push_back({file_, line, std::move(key), std::move(message)});
  }
  void add(InputProblem p) { list_.push_back(std::move(p)); }
  bool any() const { return !list_.empty(); }
  void throw_if_any() const {
    if (!list_.empty()) throw InputError(list_);
  }
  const std::string& file() const { return file_; }
  const std::vector<InputProblem>& list() const { return list_; }

 private:
  std::string file_;
  std::vector<InputProblem> list_;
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

}  // namespace shipman::toml_reader
