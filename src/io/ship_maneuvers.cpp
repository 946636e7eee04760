// [maneuvers] of a ship file (docs/ship-file.md section 5): the turning circles, zig-zags,
// spiral, pull-outs and reverse spiral to run, or the 1965 standard set less what the
// ship's steering gear cannot do. Part of the ship-file loader (io/ship_reader.hpp).

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "io/ship_reader.hpp"
#include "io/toml_text.hpp"
#include "shipman/core/units.hpp"
#include "shipman/prediction/validate.hpp"

namespace shipman::ship_reader {
namespace {

using toml_reader::section;
using toml_text::line_of;
using units::Dimension;

/// [maneuvers.reverse_spiral]
ReverseSpiralSpec read_reverse_spiral(Reader& r, const toml::node& rn) {
  Section rs(r.d, rn.as_table(), "maneuvers.reverse_spiral", line_of(rn));
  if (!rn.is_table()) r.d.add(line_of(rn), "maneuvers.reverse_spiral", "expected a table [maneuvers.reverse_spiral]");
  ReverseSpiralSpec reverse;
  const auto from = rs.number("from_deg_s", true), to = rs.number("to_deg_s", true), step = rs.number("step_deg_s", true);
  if (from && to && step) {
    if (const std::string why = yaw_rate_sweep_problem(*from, *to, *step); !why.empty())
      r.d.add(rs.key_line("step_deg_s"), rs.key("step_deg_s"), why);
    else
      reverse.yaw_rates = yaw_rate_sweep(*from, *to, *step);
  }
  if (auto m = rs.number("max_time_s", false)) reverse.max_time = *m;
  if (auto kp = rs.number("gain_s", false)) reverse.kp = *kp;
  rs.finish();
  return reverse;
}

/// [[maneuvers.zigzag]]
void read_zigzags(Reader& r, const toml::node& zn, std::vector<ZigzagSpec>& zigzags) {
  const toml::array* arr = zn.as_array();
  if (!arr || !arr->is_array_of_tables()) {
    r.d.add(line_of(zn), "maneuvers.zigzag", "expected [[maneuvers.zigzag]] tables");
    return;
  }
  for (std::size_t i = 0; i < arr->size(); ++i) {
    Section z(r.d, arr->get(i)->as_table(), fmt::format("maneuvers.zigzag[{}]", i), line_of(*arr->get(i)));
    ZigzagSpec spec;
    const auto rud = z.number("rudder_deg", true), hdg = z.number("heading_deg", true);
    const auto first = z.choice("first", false, {"starboard", "port"});
    const auto dur = z.number("duration_s", false);
    spec.rudder = units::rad(rud.value_or(0));
    spec.heading = units::rad(hdg.value_or(0));
    spec.first_side = first.value_or("starboard") == "port" ? 1 : -1;
    spec.duration = dur.value_or(550);
    zigzags.push_back(spec);
    z.finish();
  }
}

/// [maneuvers.spiral]
SpiralSpec read_spiral(Reader& r, const toml::node& sn) {
  Section sp(r.d, sn.as_table(), "maneuvers.spiral", line_of(sn));
  if (!sn.is_table()) r.d.add(line_of(sn), "maneuvers.spiral", "expected a table [maneuvers.spiral]");
  SpiralSpec spiral;
  const auto dsm = sp.numbers("dsm_deg", true), dsmd = sp.numbers("dsmd_deg", true);
  if (dsm && dsm->size() != 4)
    r.d.add(sp.key_line("dsm_deg"), sp.key("dsm_deg"), fmt::format("expected 4 angles DSM1..DSM4, found {}", dsm->size()));
  if (dsmd && dsmd->size() != 3)
    r.d.add(sp.key_line("dsmd_deg"), sp.key("dsmd_deg"), fmt::format("expected 3 steps DSMD1..DSMD3, found {}", dsmd->size()));
  if (dsm && dsm->size() == 4)
    for (std::size_t i = 0; i < 4; ++i) spiral.dsm[i] = units::rad((*dsm)[i]);
  if (dsmd && dsmd->size() == 3)
    for (std::size_t i = 0; i < 3; ++i) spiral.dsmd[i] = units::rad((*dsmd)[i]);
  if (auto m = sp.number("max_step_time_s", false)) spiral.max_step_time = *m;
  sp.finish();
  return spiral;
}

/// Without [maneuvers]: the 1965 standard set, less what this ship's steering gear cannot do.
void reduce_to_gear(Reader& r, PredictionSpec& spec) {
  const ShipData& ship = r.out.ship;
  const double max = ship.steering.max_angle * (1 + 1e-12);
  auto& tr = spec.turning_parameter_rudders;
  const std::size_t before = tr.size();
  tr.erase(std::remove_if(tr.begin(), tr.end(), [&](double a) { return a > max; }), tr.end());
  auto& tc = spec.turning_circle_rudders;
  tc.erase(std::remove_if(tc.begin(), tc.end(), [&](double a) { return std::abs(a) > max; }), tc.end());
  auto& zz = spec.zigzags;
  zz.erase(std::remove_if(zz.begin(), zz.end(), [&](const ZigzagSpec& z) { return z.rudder > max; }), zz.end());
  auto& po = spec.pull_out_rudders;
  po.erase(std::remove_if(po.begin(), po.end(), [&](double a) { return std::abs(a) > max; }), po.end());
  const bool spiral_too_big = spec.spiral && spec.spiral->dsm[0] > max;
  if (spiral_too_big) spec.spiral.reset();
  if (tr.size() != before || spiral_too_big)
    r.d.warn(0, "maneuvers",
             fmt::format("the 1965 standard maneuvers exceed steering.max_angle = {} deg and were "
                         "reduced; give a [maneuvers] section to choose them",
                         std::round(units::deg(ship.steering.max_angle) * 1e9) / 1e9));
}

}  // namespace

/// [maneuvers], or the 1965 standard set.
void read_maneuvers(Reader& r) {
  Section s = section(r.d, r.top, r.root, "maneuvers", false);
  ShipFile& out = r.out;
  out.maneuvers_given = s.present();
  PredictionSpec spec = out.maneuvers_given ? PredictionSpec{} : standard_1965_spec();
  if (auto v = s.numbers("turning_parameter_rudder_deg", false))
    for (double a : *v) spec.turning_parameter_rudders.push_back(units::rad(a));
  if (auto v = s.numbers("turning_circle_rudder_deg", false))
    for (double a : *v) spec.turning_circle_rudders.push_back(units::rad(a));
  if (auto h = s.number("turning_heading_change_deg", false)) spec.turning_heading_change = units::rad(*h);
  if (auto imo = s.boolean("imo", false)) spec.imo = *imo;
  else if (out.maneuvers_given) spec.imo = true;
  if (auto stop = s.boolean("crash_stop", false)) spec.crash_stop = *stop;
  else if (out.maneuvers_given) spec.crash_stop = true;
  if (auto v = s.numbers("pull_out_rudder_deg", false)) {
    spec.pull_out_rudders.clear();
    for (double a : *v) spec.pull_out_rudders.push_back(units::rad(a));
  }
  s.allow("zigzag");
  s.allow("spiral");
  s.allow("reverse_spiral");
  const toml::table* m = s.present() ? r.root["maneuvers"].as_table() : nullptr;
  if (const toml::node* rn = m ? m->get("reverse_spiral") : nullptr) spec.reverse_spiral = read_reverse_spiral(r, *rn);
  if (const toml::node* zn = m ? m->get("zigzag") : nullptr) read_zigzags(r, *zn, spec.zigzags);
  if (const toml::node* sn = m ? m->get("spiral") : nullptr) spec.spiral = read_spiral(r, *sn);
  s.finish();
  if (!out.maneuvers_given) reduce_to_gear(r, spec);
  out.maneuvers = spec;
}

}  // namespace shipman::ship_reader
