#include "io/stopping_tables.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <string>

#include "io/toml_text.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/propeller_library.hpp"
#include "shipman/model/validate.hpp"

namespace shipman {
namespace {

using toml_reader::Problems;
using toml_reader::Section;
using units::Dimension;

/// Sourced defaults (docs/stopping.md section 3 gives the sources).
constexpr double kTurbineAsternPower = 0.40;  // Cockcroft & Lameijer, Rule 8: geared steam turbines "about 40%"
constexpr double kDieselAsternPower = 0.80;   // Cockcroft & Lameijer, Rule 8: diesels "usually over 80%"
constexpr double kDieselBrakeRevolutions = 0.30;  // air braking below 20-40 % of MCR rpm (docs/stopping.md)
constexpr double kSideForce = 0.04;  // van Berlekom & Goddard (1972): YT = 0.04 of the thrust (MSS tanker.m)
constexpr double kBlendLow = 0.2, kBlendHigh = 0.4;  // the team's choice, stated (docs/stopping.md section 4)
constexpr double kTimeLimit = 3600;  // [s]

Section subsection(Problems& d, Section& parent, const toml::table* parent_table, const char* name) {
  parent.allow(name);
  const std::string key = parent.key(name);
  const toml::node* n = parent_table ? parent_table->get(name) : nullptr;
  if (!n) return Section(d, nullptr, key, parent.line());
  if (!n->is_table()) {
    d.add(toml_text::line_of(*n), key, fmt::format("expected a table [{}]", key));
    return Section(d, nullptr, key, toml_text::line_of(*n));
  }
  return Section(d, n->as_table(), key, toml_text::line_of(*n));
}

/// A ratio of [stopping.engine] (its bounds are validate()'s: stopping_engine_ratio).
double fraction(Section& s, const char* key, bool required, std::optional<double> fallback) {
  const auto v = s.number(key, required && !fallback, fmt::format("{}, a number", stopping_engine_ratio(key).what));
  return v.value_or(fallback.value_or(0));
}

double duration(Section& s, const char* key, bool required, std::optional<double> fallback) {
  const auto v = s.quantity(key, Dimension::Time, required && !fallback);
  return v.value_or(fallback.value_or(0));
}

void read_propeller(Problems& d, Section& s, const StoppingContext& ctx, StoppingData& out) {
  StoppingPropeller& p = out.propeller;
  const ShipData& ship = *ctx.ship;
  const StopFromHull& hull = ctx.hull;
  p.diameter = hull.diameter.value_or(0);
  p.wake_fraction = hull.wake_fraction.value_or(0);
  p.thrust_deduction = hull.thrust_deduction.value_or(0);
  p.count = hull.propeller_count;
  const auto form = s.choice("form", false, {"four_quadrant", "thrust_polynomial"}).value_or("four_quadrant");
  if (form == "thrust_polynomial") {
    p.form = StoppingPropellerForm::ThrustPolynomial;
    // Without the ship's thrust polynomial in u and n, validate() refuses the form.
    const ThrustPolynomialPropulsion* tp = thrust_polynomial_of(ship);
    if (tp && tp->thrust.kind == PropellerPolynomialKind::SpeedRevolutions) {
      p.polynomial = *tp;
      p.wake_fraction = tp->wake_fraction;
      p.thrust_deduction = tp->thrust_deduction;
    }
    out.assumptions_propeller = "the ship's thrust polynomial, with n|n| and u|u| astern";
    s.finish();
    return;
  }
  if (!hull.wake_fraction) d.add(0, "propeller.wake_fraction", "missing; the crash stop's propeller needs w");
  if (!hull.thrust_deduction) d.add(0, "propeller.thrust_deduction", "missing; the crash stop's propeller needs t");
  // A diameter given but out of range is the hull model's validation's to report.
  if (!hull.diameter) d.add(0, "propeller.diameter", "missing; the crash stop's propeller needs its diameter");
  const auto series = s.string("series", false);
  const auto own = s.numbers("ct_a", false);
  if (series && own) {
    d.add(s.key_line("ct_a"), s.key("ct_a"),
          fmt::format("expected a bundled series or the coefficients ct_a, ct_b, cq_a, cq_b, found both (series at line {})",
                      s.key_line("series")));
    return;
  }
  if (own) {
    p.coefficients.ct_a = *own;
    const auto ct_b = s.numbers("ct_b", true), cq_a = s.numbers("cq_a", true), cq_b = s.numbers("cq_b", true);
    p.coefficients.ct_b = ct_b.value_or(std::vector<double>{});
    p.coefficients.cq_a = cq_a.value_or(std::vector<double>{});
    p.coefficients.cq_b = cq_b.value_or(std::vector<double>{});
    const std::size_t n = p.coefficients.ct_a.size();
    if (n == 0)
      d.add(s.key_line("ct_a"), s.key("ct_a"), "expected at least one coefficient (A_0), found an empty array");
    else if (ct_b && cq_a && cq_b &&
             (ct_b->size() != n || cq_a->size() != n || cq_b->size() != n))
      d.add(s.key_line("ct_a"), s.key("ct_a"),
            fmt::format("expected ct_a, ct_b, cq_a and cq_b of one length (A_0..A_N, B_0..B_N); found {}, {}, {}, {}",
                        n, ct_b->size(), cq_a->size(), cq_b->size()));
    p.pitch_ratio = ship.particulars.pitch_ratio.value_or(0);
    out.assumptions_propeller = fmt::format("the ship file's own four-quadrant coefficients ({} terms)", n);
    s.finish();
    return;
  }
  if (!series) {
    d.add(s.line(), s.key("series"),
          "missing; name a bundled four-quadrant series (e.g. \"B4-70\", docs/stopping.md) or give ct_a, ct_b, cq_a, cq_b");
    s.finish();
    return;
  }
  const FourQuadrantLibrary& lib = bundled_four_quadrant_library();
  const FourQuadrantSeries* found = lib.find(*series);
  if (!found) {
    std::string names;
    for (const auto& x : lib.series) names += (names.empty() ? "" : ", ") + x.name;
    d.add(s.key_line("series"), s.key("series"), fmt::format("unknown series; expected one of the bundled ones, {}; found \"{}\"", names, *series));
    s.allow("pitch_ratio");
    s.finish();
    return;
  }
  const auto pd_given = s.number("pitch_ratio", false);
  const std::optional<double> pd = pd_given ? pd_given : ship.particulars.pitch_ratio;
  if (!pd) {
    d.add(s.line(), s.key("pitch_ratio"), hull.pitch_ratio_missing);
  } else if (auto c = at_pitch_ratio(*found, *pd)) {
    p.coefficients = *c;
    p.series = found->name;
    p.pitch_ratio = *pd;
    out.assumptions_propeller = fmt::format("Wageningen {} at P/D {:g} (four-quadrant data of Roddy, Hess & Faller 2006)",
                                            found->name, *pd);
  } else {
    std::string pds;
    for (double x : found->pitch_ratios) pds += fmt::format("{}{:g}", pds.empty() ? "" : ", ", x);
    d.add(pd_given ? s.key_line("pitch_ratio") : s.line(), pd_given ? s.key("pitch_ratio") : "propeller.pitch_ratio",
          fmt::format("expected P/D within the {} series' tabulated pitch ratios ({}), found {:g}: it is not "
                      "extrapolated{}",
                      found->name, pds, *pd,
                      pd_given ? "" : " (stopping.propeller.pitch_ratio reads the series at another P/D)"));
  }
  s.finish();
}

void read_engine(Problems& d, Section& s, const StoppingContext& ctx, StoppingData& out) {
  StoppingEngine& e = out.engine;
  const ShipData& ship = *ctx.ship;
  // The default kind follows [power_plant] law: the turbine's constant power, the diesel's constant torque.
  std::optional<std::string> implied;
  if (const PropulsionData* prop = propulsion_of(ship); prop && !prop->plant.constant_rpm) {
    if (prop->plant.torque_exponent == -1) implied = "turbine";
    if (prop->plant.torque_exponent == 0) implied = "diesel";
  }
  if (!s.present() && !implied) {
    d.add(s.line(), s.key("type"),
          "missing section [stopping.engine]; expected its type (turbine, diesel or revolutions) and that kind's keys");
    return;
  }
  const auto type = s.choice("type", !implied, {"turbine", "diesel", "revolutions"});
  const std::string kind = type.value_or(implied.value_or("revolutions"));
  auto rating = [&] {
    e.rated_power = s.quantity("rated_power", Dimension::Power, false);
    e.rated_revolutions = s.quantity("rated_revolutions", Dimension::RotationRate, false);
  };
  auto rated = [&] {
    if (!e.rated_power) return std::string("the approach power");
    // In the ship's report units (hp for an imperial ship, kW otherwise).
    return ship.display.imperial ? fmt::format("the rated {:.0f} hp", *e.rated_power / units::kHorsepower)
                                 : fmt::format("the rated {:.0f} kW", *e.rated_power / 1e3);
  };
  auto inertia = [&] {
    e.shaft_inertia = s.quantity("shaft_inertia", Dimension::MomentOfInertia, true).value_or(1);
  };
  if (kind == "turbine") {
    e.kind = EngineKind::SteamTurbine;
    auto& t = e.turbine;
    t.astern_power = fraction(s, "astern_power", true, kTurbineAsternPower);
    t.torque_limit = fraction(s, "torque_limit", true, std::nullopt);
    t.reversal_time = duration(s, "reversal_time", true, std::nullopt);
    inertia();
    rating();
    out.assumptions_engine =
        fmt::format("steam turbine, astern {:.0f} % of {}, torque at most {:.0f} % of the rated torque, steam "
                    "reversed over {:g} s",
                    100 * t.astern_power, rated(), 100 * t.torque_limit, t.reversal_time);
  } else if (kind == "diesel") {
    e.kind = EngineKind::Diesel;
    auto& g = e.diesel;
    g.fuel_off_time = duration(s, "fuel_off_time", true, std::nullopt);
    g.brake_revolutions = fraction(s, "brake_revolutions", true, kDieselBrakeRevolutions);
    g.brake_torque = fraction(s, "brake_torque", true, std::nullopt);
    g.restart_delay = duration(s, "restart_delay", true, std::nullopt);
    g.start_torque = fraction(s, "start_torque", true, std::nullopt);
    g.astern_power = fraction(s, "astern_power", true, kDieselAsternPower);
    g.torque_limit = fraction(s, "torque_limit", true, std::nullopt);
    inertia();
    rating();
    out.assumptions_engine = fmt::format(
        "diesel, fuel off over {:g} s, air brake below {:.0f} % of the rated rpm, restart astern after {:g} s, astern "
        "{:.0f} % of {}",
        g.fuel_off_time, 100 * g.brake_revolutions, g.restart_delay, 100 * g.astern_power, rated());
  } else {
    e.kind = EngineKind::Revolutions;
    auto& r = e.revolutions;
    r.astern_revolutions = fraction(s, "astern_revolutions", true, std::nullopt);
    r.reversal_time = duration(s, "reversal_time", true, std::nullopt);
    r.time_constant = duration(s, "time_constant", false, 0.0);
    out.assumptions_engine = fmt::format("revolutions commanded to {:.0f} % of n0 astern over {:g} s{}",
                                         100 * r.astern_revolutions, r.reversal_time,
                                         r.time_constant > 0 ? fmt::format(", lagged by {:g} s", r.time_constant) : "");
  }
  s.finish();
}

/// R(u) from the hull model's data (StopFromHull): the EHP table, the thrust polynomial's
/// resistance law, or R'_0.
void set_resistance(Problems& d, const StoppingContext& ctx, StoppingHull& h) {
  if (ctx.hull.resistance_speeds.empty()) {
    d.add(0, "stopping", ctx.hull.resistance_missing);
    return;
  }
  h.resistance_speeds = ctx.hull.resistance_speeds;
  h.resistance = ctx.hull.resistance;
}

/// validate(StoppingData), placed at the line of its key: only for values the file gave
/// (a key not given took a default within bounds, or is missing and said so) and could be
/// read (a key with a problem already has its message).
void place_library_checks(Problems& d, const StoppingData& out, const ShipData& ship) {
  const std::vector<InputProblem> read = d.list();
  for (const InputProblem& p : validate(out, ship)) {
    const auto given = d.key_lines.find(p.key);
    if (given == d.key_lines.end()) continue;
    if (std::any_of(read.begin(), read.end(), [&](const InputProblem& q) { return q.key == p.key; })) continue;
    d.add(given->second, p.key, p.message);
  }
}

}  // namespace

std::optional<StoppingData> read_stopping_tables(Problems& d, Section& top, const toml::table& root,
                                                 const StoppingContext& ctx) {
  Section s = toml_reader::section(d, top, root, "stopping", false);
  if (!s.present()) return std::nullopt;
  const toml::table* table = root.get("stopping")->as_table();
  const ShipData& ship = *ctx.ship;
  StoppingData out;
  out.water_density = ctx.hull.water_density.value_or(0);
  if (!(out.water_density > 0)) d.add(0, "particulars.water_density", "missing; the crash stop needs the water density");

  out.rudder = s.quantity("rudder", Dimension::Angle, false).value_or(0);
  out.time_limit = s.quantity("time_limit", Dimension::Time, false).value_or(kTimeLimit);
  out.large_ship_allowance = s.boolean("large_ship_allowance", false).value_or(false);

  StoppingHull& h = out.hull;
  const auto& pp = ship.particulars;
  const std::optional<double> mean_draft = ctx.hull.mean_draft;
  const auto draft = s.quantity("draft", Dimension::Length, !mean_draft);
  h.draft = draft.value_or(mean_draft.value_or(0));
  const auto cd = s.number("cross_flow_drag", !(pp.beam && h.draft > 0), "C_D, a number");
  if (cd) {
    h.cross_flow_drag = *cd;
  } else if (pp.beam && h.draft > 0) {
    h.cross_flow_drag = hoerner_cross_flow_drag(*pp.beam / (2 * h.draft));
  }
  h.blend_low = kBlendLow;
  h.blend_high = kBlendHigh;
  if (const auto blend = s.numbers("blend_speeds", false)) {
    if (blend->size() != 2)  // the values of a pair are validate()'s
      d.add(s.key_line("blend_speeds"), s.key("blend_speeds"),
            fmt::format("expected [LOW, HIGH], fractions of the approach speed with 0 <= LOW < HIGH <= 1, found [{}]",
                        fmt::join(*blend, ", ")));
    else {
      h.blend_low = (*blend)[0];
      h.blend_high = (*blend)[1];
    }
  }
  const int count = ctx.hull.propeller_count;
  h.propeller_side_force =
      s.number("propeller_side_force", false).value_or(count == 1 ? kSideForce : 0.0);
  set_resistance(d, ctx, h);

  Section propeller = subsection(d, s, table, "propeller");
  if (!propeller.present())
    d.add(s.line(), "stopping.propeller", "missing section [stopping.propeller]; expected a bundled series (and P/D) or the coefficients ct_a, ct_b, "
          "cq_a, cq_b");
  else
    read_propeller(d, propeller, ctx, out);
  Section engine = subsection(d, s, table, "engine");
  read_engine(d, engine, ctx, out);
  place_library_checks(d, out, ship);
  s.finish();
  out.assumptions = fmt::format("{}; {}; C_D {:.2f}", out.assumptions_engine, out.assumptions_propeller,
                                h.cross_flow_drag);
  return out;
}

}  // namespace shipman
