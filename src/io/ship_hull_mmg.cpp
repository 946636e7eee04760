// The MMG model's part of the ship file (docs/ship-file.md section 6, docs/mmg.md): no
// Abkowitz key in [model], no [propeller], and the [mmg] tables (io/mmg_tables.hpp).

#include <fmt/format.h>

#include "io/mmg_tables.hpp"
#include "io/ship_reader.hpp"
#include "io/stopping_tables.hpp"
#include "io/toml_text.hpp"

namespace shipman::ship_reader {

void read_model_keys(Reader& r, Section& s, MmgParameters&) {
  // The MMG model's parameters are its own (docs/mmg.md): the Abkowitz keys mean nothing to it.
  for (const char* k : {"speed_scaling", "coefficient_scale", "rigid_body", "mass_prime", "xg_prime", "iz_prime"})
    if (s.node(k, false, ""))
      r.d.add(s.key_line(k), s.key(k), "only for the Abkowitz model; with type = \"mmg\" the [mmg] tables give the ship");
}

// An MMG ship gives its propeller in [mmg.propeller].
void read_model_propeller(Reader&, MmgParameters&) {}

/// `[model] type = "mmg"`: the [mmg] tables instead of the Abkowitz ones.
void read_model_tables(Reader& r, MmgParameters& data) {
  for (const char* table : {"coefficients", "propulsion", "resistance", "open_water", "power_plant", "rudder", "propeller"}) {
    r.top.allow(table);
    if (const toml::node* n = r.root.get(table))
      r.d.add(toml_text::line_of(*n), table,
              fmt::format("[{}] belongs to the Abkowitz model; with [model] type = \"mmg\" the ship is given by "
                          "[mmg], [mmg.hull], [mmg.propeller] and [mmg.rudder] (docs/ship-file.md section 6)",
                          table));
  }
  data = read_mmg_tables(r.d, r.top, r.root, r.rho);
  r.out.ship.particulars.propeller_diameter = data.propeller.diameter;  // printed on page 1
}

StopFromHull stop_from_hull(const Reader& r, const MmgParameters& m) {
  const ShipData& ship = r.out.ship;
  StopFromHull h;
  h.diameter = m.propeller.diameter;
  h.wake_fraction = m.propeller.wake_fraction;
  h.thrust_deduction = m.propeller.thrust_deduction;
  h.propeller_count = 1;
  h.water_density = m.water_density;
  h.mean_draft = m.draft;
  h.pitch_ratio_missing = "missing; expected the propeller's P/D (at 0.7 R), a number";
  // R = 1/2 rho L d U^2 R'_0 (docs/mmg.md section 4), at the approach speed: the stop's
  // R(u) scales it with u^2.
  const double k = 0.5 * m.water_density * ship.particulars.length_between_perpendiculars * m.draft * m.hull.R0;
  h.resistance_speeds = {ship.approach_speed};
  h.resistance = {k * ship.approach_speed * ship.approach_speed};
  return h;
}

}  // namespace shipman::ship_reader
