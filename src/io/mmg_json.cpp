// The MMG model's part of results.json (docs/results.md section 3.3a): its keys of "ship", the
// "mmg" parameters and the "self_propulsion" point, and its linear derivatives as
// "coefficients" (io/hull_json.hpp).
#include "io/hull_json.hpp"

#include "shipman/io/mmg_parameter_list.hpp"

namespace shipman::results_json_detail {
namespace {

/// The MMG parameters as used, in the ship file's tables and keys, each with its unit
/// suffix (docs/results.md section 3.3a); K_T as the array [k0, k1, k2].
ordered_json mmg_json(const MmgModel& model) {
  ordered_json o;
  for (const MmgParameterRow& r : mmg_parameter_rows(model.parameters(), model.revolutions())) {
    ordered_json& table = r.table == "mmg" ? o : o[std::string(r.table.substr(4))];
    const std::string key = std::string(r.key) + std::string(r.json_suffix);
    if (r.key == "K_T") {
      if (!table.contains(key)) table[key] = ordered_json::array();
      table[key].push_back(number(r.value));
    } else {
      table[key] = number(r.value);
    }
    if (r.key == "n_P") table["n_P_solved"] = !model.parameters().propeller.revolutions.has_value();
  }
  return o;
}

ordered_json self_propulsion_json(const MmgModel& model) {
  const MmgSelfPropulsion s = model.self_propulsion();
  ordered_json o;
  o["speed_m_s"] = number(model.approach_speed());
  o["revolutions_rev_s"] = number(s.revolutions);
  o["revolutions_rpm"] = number(s.revolutions * 60);
  o["solved"] = s.solved;
  o["J_P"] = number(s.advance);
  o["K_T"] = number(s.kt);
  o["wake_1_minus_w_P0"] = number(s.wake);
  o["thrust_N"] = number(s.thrust);
  o["net_thrust_N"] = number((1 - model.parameters().propeller.thrust_deduction) * s.thrust);
  o["resistance_N"] = number(s.resistance);
  o["surge_force_N"] = number(s.surge_force);
  return o;
}

}  // namespace

/// An MMG ship carries its rigid body apart and its own propeller and rudder.
void model_json(ordered_json& s, const Prediction&, const MmgModel& model) {
  s["rigid_body"] = "separate";
  s["surge_force"] = "mmg";
  s["rudder_inflow"] = "mmg";
  s["approach_revolutions_rev_s"] = number(model.approach_revolutions());
  s["model"] = MmgParameters::kType;
  s["coefficients_kind"] = "linear_derivatives";
}

void model_objects(ordered_json& j, const MmgModel& model) {
  j["mmg"] = mmg_json(model);
  j["self_propulsion"] = self_propulsion_json(model);
}

void coefficients_json(ordered_json& c, const Prediction&, const MmgModel& model) {
  using enum Coef;
  const Coefficients d = model.linear_derivatives();
  for (const Coef k : {XUDOT, XU, YVDOT, YRDOT, YV, YR, YD, NVDOT, NRDOT, NV, NR, ND})
    c[monomial_name(monomial_of(k))] = number(d[k]);
}
}  // namespace shipman::results_json_detail
