// The Abkowitz model's part of the ship file (docs/ship-file.md sections 2-4): its keys of
// [model], the [propeller] table and its own tables, [coefficients], [propulsion] with the
// X fit's tables, and [rudder] (io/ship_reader.hpp).

#include <algorithm>
#include <fmt/format.h>

#include "io/ship_reader.hpp"
#include "io/stopping_tables.hpp"
#include "shipman/propulsion/thrust_polynomial.hpp"
#include "io/toml_text.hpp"
#include "shipman/io/names.hpp"

namespace shipman::ship_reader {

void read_model_keys(Reader& r, Section& s, AbkowitzData& data) {
  ShipData& ship = r.out.ship;
  if (const auto scaling = s.choice("speed_scaling", false, names_of<SpeedScaling>()))
    data.scaling = *parse_name<SpeedScaling>(*scaling);
  if (auto sc = s.number("coefficient_scale", false)) {
    if (!(*sc > 0))
      r.d.add(s.key_line("coefficient_scale"), s.key("coefficient_scale"), fmt::format("must be positive, found {}", *sc));
    else r.scale = *sc;
  }
  if (const auto rb = s.choice("rigid_body", false, names_of<RigidBodyTerms>()))
    data.rigid_body.terms = *parse_name<RigidBodyTerms>(*rb);
  if (auto m = s.number("mass_prime", false)) data.rigid_body.mass = *m * r.scale;
  if (auto xg = s.number("xg_prime", false)) data.rigid_body.xg = *xg;  // a ratio of lengths: not scaled
  if (auto iz = s.number("iz_prime", false)) ship.iz_prime = data.rigid_body.iz = *iz * r.scale;
  if (data.scaling == SpeedScaling::TotalSpeed && data.rigid_body.terms == RigidBodyTerms::Included &&
      !data.rigid_body.mass)
    r.d.warn(s.key_line("speed_scaling"), s.key("speed_scaling"),
             "the coefficients include the rigid body (model.rigid_body = \"included\") and model.mass_prime is not "
             "given: the centripetal terms held by YR and NR act with the total speed U instead of u (docs/model.md "
             "section 3.3); give model.mass_prime (and xg_prime) to make them exact");
}

void read_model_propeller(Reader& r, AbkowitzData&) { read_propeller(r); }

void read_model_tables(Reader& r, AbkowitzData&) {
  if (const toml::node* n = r.root.get("mmg"))
    r.d.add(toml_text::line_of(*n), "mmg", "the [mmg] tables need [model] type = \"mmg\" (the default is the Abkowitz model)");
  r.top.allow("mmg");
  read_coefficients(r);
  read_propulsion(r);
  read_rudder(r);
}

StopFromHull stop_from_hull(const Reader& r, const AbkowitzData& data) {
  const ShipData& ship = r.out.ship;
  const Particulars& pp = ship.particulars;
  StopFromHull h;
  h.diameter = pp.propeller_diameter;
  h.wake_fraction = r.wake;
  h.thrust_deduction = r.thrust_deduction;
  h.propeller_count = pp.propeller_count;
  h.water_density = r.rho;
  if (pp.draft_forward && pp.draft_aft) h.mean_draft = 0.5 * (*pp.draft_forward + *pp.draft_aft);
  h.pitch_ratio_missing = "missing; expected the propeller's P/D here or as [propeller] pitch_ratio";
  h.resistance_missing = "the crash stop needs the resistance: give [resistance] (the EHP table) or a thrust polynomial";
  if (data.propulsion && !data.propulsion->speeds.empty()) {
    // The table is validated after loading (model/validate.cpp: equal lengths, positive
    // speeds); here, before that, read only the rows it can hold.
    const auto& speeds = data.propulsion->speeds;
    const auto& power = data.propulsion->effective_power;
    for (std::size_t i = 0; i < std::min(speeds.size(), power.size()); ++i) {
      if (!(speeds[i] > 0)) continue;
      h.resistance_speeds.push_back(speeds[i]);
      h.resistance.push_back(power[i] / speeds[i]);
    }
  } else if (data.forms.thrust_polynomial) {
    for (int i = 1; i <= 24; ++i) {
      const double u = ship.approach_speed * i / 20.0;
      h.resistance_speeds.push_back(u);
      h.resistance.push_back(resistance(*data.forms.thrust_polynomial, u));
    }
  }
  return h;
}

}  // namespace shipman::ship_reader
