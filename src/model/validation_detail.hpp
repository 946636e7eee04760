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
#include "shipman/model/ship.hpp"
#include "shipman/model/validate.hpp"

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

/// "must be positive, found ..." for a quantity: as written when known, else in SI.
inline void positive(Problems& P, const WrittenAs& w, const std::string& key, const std::optional<double>& v,
              std::string_view si_unit) {
  if (!v || (*v > 0 && std::isfinite(*v))) return;
  const auto it = w.text.find(key);
  P.add(key, fmt::format("must be {}, found {}", std::isfinite(*v) ? "positive" : "a positive finite number",
                         it != w.text.end() ? "\"" + it->second + "\"" : fmt::format("{:g} {}", *v, si_unit)));
}

inline void increasing(Problems& P, const std::string& key, const std::vector<double>& v, double factor) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) {
      P.add(indexed(key, i), fmt::format("values must be strictly increasing, found {:.6g} after {:.6g}", v[i] / factor,
                                         v[i - 1] / factor));
      return;
    }
}


/// The hull model's own checks, one overload per HullData alternative, in the model's own
/// file (validate_abkowitz.cpp, validate_mmg.cpp); validate(const ShipData&) calls the
/// ship's through std::visit.
void validate_model(Problems& P, const ShipData& ship, const AbkowitzData& data, const WrittenAs& w);
void validate_model(Problems& P, const ShipData& ship, const MmgParameters& data, const WrittenAs& w);

}  // namespace shipman::validation_detail
