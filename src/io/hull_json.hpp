#pragma once
// What each hull model puts in results.json (docs/results.md): one block of overloads per
// model of HullData (model/hull_data.hpp), each model's in its own file (abkowitz:
// results_json.cpp, beside the 1965 objects; mmg: mmg_json.cpp), called through
// HullModel::visit; and the number forms every writer shares. Private to the library.

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "shipman/core/units.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/prediction/results.hpp"

namespace shipman::results_json_detail {

using nlohmann::ordered_json;
using units::deg;

inline ordered_json number(double v) {
  if (!std::isfinite(v)) return nullptr;
  return v == 0 ? 0.0 : v;  // no -0
}
/// An angle that was given in whole or decimal degrees: 15, not 14.999999999999998.
inline ordered_json given_degrees(double radians) { return number(std::round(deg(radians) * 1e9) / 1e9); }
inline ordered_json number(const std::optional<double>& v, double scale = 1.0) {
  return v ? number(*v * scale) : ordered_json(nullptr);
}
inline ordered_json degrees(const std::optional<double>& v) {
  return v ? number(deg(*v)) : ordered_json(nullptr);
}
inline ordered_json numbers(const std::vector<double>& v, double scale = 1.0) {
  ordered_json a = ordered_json::array();
  for (double x : v) a.push_back(number(x * scale));
  return a;
}

// The keys of "ship" on how the model is made (rigid_body, surge_force, rudder_inflow,
// approach_revolutions_rev_s, model, coefficients_kind, in that order); the model's objects
// beside it ("mmg", "self_propulsion"); "coefficients": its coefficients as used, or the
// linear derivatives the stability is computed from.
void model_json(ordered_json& ship, const Prediction& p, const AbkowitzModel& model);
void model_objects(ordered_json& results, const AbkowitzModel& model);
void coefficients_json(ordered_json& coefficients, const Prediction& p, const AbkowitzModel& model);

void model_json(ordered_json& ship, const Prediction& p, const MmgModel& model);
void model_objects(ordered_json& results, const MmgModel& model);
void coefficients_json(ordered_json& coefficients, const Prediction& p, const MmgModel& model);

}  // namespace shipman::results_json_detail
