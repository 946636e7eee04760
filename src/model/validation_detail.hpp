#pragma once
// What the validation files share (src/model/validate.cpp, src/prediction/validate.cpp):
// the list of problems under construction and how values are quoted. Private to the library.

#include <cmath>
#include <fmt/format.h>
#include <string>
#include <utility>
#include <vector>

#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"

namespace shipman::validation_detail {

/// Problems under construction; file and line are left to the reader of a file.
class Problems {
 public:
  void add(std::string key, std::string message) { list.push_back({"", 0, std::move(key), std::move(message)}); }
  std::vector<InputProblem> list;
};

/// Degrees as a user typed them: the round trip through radians undone to 1e-9.
inline std::string deg_text(double radians) { return fmt::format("{}", std::round(units::deg(radians) * 1e9) / 1e9); }

inline std::string indexed(const std::string& key, std::size_t i) { return fmt::format("{}[{}]", key, i); }

}  // namespace shipman::validation_detail
