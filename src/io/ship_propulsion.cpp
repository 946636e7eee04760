// [propulsion], [resistance], [open_water], [power_plant] and [rudder] of a ship file
// (docs/ship-file.md section 4, docs/propulsion-forms.md): the data of the X fit or the
// thrust polynomial, and the rudder's inflow. Part of the ship-file loader (io/ship_reader.hpp).

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "io/ship_reader.hpp"
#include "io/toml_text.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/names.hpp"

namespace shipman::ship_reader {
namespace {

using toml_reader::section;
using toml_text::line_of;
using units::Dimension;

/// [resistance]: the EHP table, in SI.
void read_resistance(Reader& r, Section& res, PropulsionData& prop) {
  const auto su = res.choice("speed_unit", true, {"kn", "m/s", "ft/s"});
  const auto pu = res.choice("power_unit", true, {"hp", "kW", "W"});
  r.speed_unit = su.value_or("");
  r.power_unit = pu.value_or("");
  auto speeds = res.numbers("speed", true);
  auto power = res.numbers("effective_power", true);
  if (speeds && power) {
    const double sf = su ? *units::to_si(Dimension::Speed, *su) : 1.0;
    const double pf = pu ? *units::to_si(Dimension::Power, *pu) : 1.0;
    for (double& v : *speeds) v *= sf;
    for (double& v : *power) v *= pf;
    prop.speeds = *speeds;
    prop.effective_power = *power;
  }
  res.finish();
}

/// [open_water]: the propeller's curves and how they are read.
void read_open_water(Reader& r, Section& ow, PropulsionData& prop) {
  if (!ow.present())
    r.d.add(0, "open_water", "missing section [open_water]; the X fit from [resistance] needs the propeller's KT and KQ");
  auto J = ow.numbers("J", true), KT = ow.numbers("KT", true), KQ = ow.numbers("KQ", true);
  if (auto m = ow.number("max_extrapolation", false, "a distance in J (>= 0)")) prop.max_extrapolation = *m;
  if (const auto method = ow.choice("interpolation", false, names_of<Interpolation>()))
    r.out.interpolation = parse_name<Interpolation>(*method);
  if (J && KT && KQ) {
    const Interpolation m = r.out.interpolation.value_or(Interpolation::QuarticInJ2);
    const std::size_t need = m == Interpolation::QuarticInJ2 ? 5
                           : m == Interpolation::Lagrange4   ? 4
                           : m == Interpolation::Lagrange3   ? 3
                                                             : 2;
    if (J->size() < need)
      r.d.add(ow.key_line("J"), ow.key("J"),
              fmt::format("the {} interpolation needs at least {} points, found {}", name_of(m), need, J->size()));
    prop.open_water = {*J, *KT, *KQ};
  }
  ow.finish();
}

/// [power_plant]: the engine's law.
void read_power_plant(Reader& r, Section& plant, PropulsionData& prop) {
  const auto law = plant.choice("law", true, {"constant_rpm", "turbine", "diesel", "torque_exponent"});
  const auto exponent = plant.number("torque_exponent", false);
  if (law == "constant_rpm") prop.plant.constant_rpm = true;
  else if (law == "turbine") prop.plant.torque_exponent = -1;
  else if (law == "diesel") prop.plant.torque_exponent = 0;
  else if (law == "torque_exponent") {
    if (!exponent)
      r.d.add(plant.key_line("torque_exponent"), plant.key("torque_exponent"),
              "missing; law = \"torque_exponent\" needs the exponent TYPE (a number)");
    else if (*exponent < -5) prop.plant.constant_rpm = true;  // the report's convention
    else prop.plant.torque_exponent = *exponent;
  }
  if (exponent && law && *law != "torque_exponent")
    r.d.add(plant.key_line("torque_exponent"), plant.key("torque_exponent"),
            fmt::format("only allowed with law = \"torque_exponent\", found law = \"{}\"", *law));
  plant.finish();
}

/// [propulsion] form = "thrust_polynomial" (docs/propulsion-forms.md section 1).
void read_thrust_polynomial(Reader& r, Section& s) {
  ShipData& ship = r.out.ship;
  ThrustPolynomialPropulsion p;
  p.length = ship.particulars.length_between_perpendiculars;
  p.water_density = r.rho.value_or(0);
  p.diameter = ship.particulars.propeller_diameter.value_or(0);
  p.wake_fraction = r.wake.value_or(0);
  p.thrust_deduction = r.thrust_deduction.value_or(0);
  p.propellers = ship.particulars.propeller_count;
  auto polynomial = [&](const char* quadratic, const char* in_j, bool required, const char* what) {
    const auto a = s.numbers(quadratic, false), k = s.numbers(in_j, false);
    if (a && k)
      r.d.add(s.key_line(in_j), s.key(in_j), fmt::format("give one of {} and {}, not both", quadratic, in_j));
    if (!a && !k && required && !r.d.key_lines.count(s.key(quadratic)) && !r.d.key_lines.count(s.key(in_j)))
      r.d.add(s.line(), s.key(quadratic), fmt::format("missing; the thrust polynomial needs {} ({} = [a, b, c] or {} = [k0, k1, ...])", what, quadratic, in_j));
    std::optional<PropellerPolynomial> out;
    if (a) out = PropellerPolynomial{PropellerPolynomialKind::SpeedRevolutions, *a};
    else if (k) out = PropellerPolynomial{PropellerPolynomialKind::AdvanceRatio, *k};
    return out;
  };
  if (auto t = polynomial("thrust", "thrust_kt", true, "the net thrust")) p.thrust = *t;
  p.torque = polynomial("torque", "torque_kq", false, "the torque");
  if (const toml::node* n = s.node("resistance_coefficient", true, "a number or an array of numbers (CR or CR(Fn))")) {
    if (n->is_array()) {
      if (auto v = s.numbers("resistance_coefficient", true)) p.resistance.coefficients = *v;
    } else if (auto v = s.number("resistance_coefficient", true, "a number or an array of numbers (CR or CR(Fn))")) {
      p.resistance.coefficients = {*v};
    }
  }
  p.resistance.area = s.quantity("resistance_area", Dimension::Area, true).value_or(0);
  p.approach_revolutions = s.quantity("revolutions", Dimension::RotationRate, false);
  RevolutionsLaw law;
  if (const auto kind = s.choice("revolutions_law", false, {"constant", "torque_exponent", "constant_power"}))
    law.kind = *kind == "constant" ? RevolutionsLawKind::Constant
             : *kind == "torque_exponent" ? RevolutionsLawKind::TorqueExponent
                                          : RevolutionsLawKind::ConstantPower;
  const auto exponent = s.number("torque_exponent", false);
  if (law.kind == RevolutionsLawKind::TorqueExponent && !exponent)
    r.d.add(s.key_line("revolutions_law"), s.key("torque_exponent"), "missing; revolutions_law = \"torque_exponent\" needs TYPE (a number)");
  if (exponent && law.kind != RevolutionsLawKind::TorqueExponent)
    r.d.add(s.key_line("torque_exponent"), s.key("torque_exponent"), "only allowed with revolutions_law = \"torque_exponent\"");
  law.torque_exponent = exponent.value_or(0);
  if (!r.rho && !r.d.key_lines.count("particulars.water_density"))
    r.d.add(0, "particulars.water_density", "missing; the thrust polynomial needs the water density");
  abkowitz_data(r).forms.thrust_polynomial = p;
  abkowitz_data(r).forms.revolutions_law = law;
}

/// [propulsion]: which form the X force takes; "" when the section is absent.
std::string read_propulsion_form(Reader& r, Section& s) {
  if (!s.present()) return "";
  const std::string form = s.choice("form", true, {"fit", "given", "thrust_polynomial"}).value_or("");
  if (form == "thrust_polynomial") {
    read_thrust_polynomial(r, s);
  } else if (!form.empty()) {
    for (const char* k : {"thrust", "thrust_kt", "torque", "torque_kq", "resistance_coefficient", "resistance_area",
                          "revolutions", "revolutions_law", "torque_exponent"})
      if (s.node(k, false, "")) r.d.add(s.key_line(k), s.key(k), fmt::format("only allowed with form = \"thrust_polynomial\", found form = \"{}\"", form));
  }
  s.finish();
  return form;
}

}  // namespace

/// [resistance], [open_water], [power_plant]: the data of the X-coefficient fit; or
/// [propulsion] form = "thrust_polynomial".
void read_propulsion(Reader& r) {
  Problems& d = r.d;
  Section res = section(d, r.top, r.root, "resistance", false);
  Section ow = section(d, r.top, r.root, "open_water", false);
  Section plant = section(d, r.top, r.root, "power_plant", false);
  Section form_section = section(d, r.top, r.root, "propulsion", false);
  const std::string form = read_propulsion_form(r, form_section);
  if (form == "fit" && !res.present())
    d.add(form_section.key_line("form"), "propulsion.form", "\"fit\" needs the [resistance], [open_water] and [power_plant] tables");
  if ((form == "given" || form == "thrust_polynomial") && res.present()) {
    d.add(res.line(), "resistance",
          fmt::format("given with [propulsion] form = \"{}\"; the [resistance] table serves the X fit (form = \"fit\")", form));
    return;
  }
  if (!res.present()) {
    if (ow.present()) d.add(ow.line(), "open_water", "given without [resistance]; the X fit needs both");
    if (plant.present()) d.add(plant.line(), "power_plant", "given without [resistance]; the X fit needs it");
    if (!r.given.count(monomial_of(Coef::XU)) && form != "thrust_polynomial")
      d.warn(0, "coefficients.XU", "not given and no [resistance] table to fit it from: the surge has no speed damping");
    return;
  }
  PropulsionData prop;
  read_resistance(r, res, prop);
  read_open_water(r, ow, prop);
  read_power_plant(r, plant, prop);
  // Absent keys only: a key that is present but wrong has had its message already.
  auto needed = [&](bool have, const std::string& key, const char* what) {
    if (!have && !d.key_lines.count(key)) d.add(0, key, std::string("missing; the X fit from [resistance] needs ") + what);
  };
  needed(r.wake.has_value(), "propeller.wake_fraction", "the wake fraction w");
  needed(r.thrust_deduction.has_value(), "propeller.thrust_deduction", "the thrust deduction t");
  needed(r.rho.has_value(), "particulars.water_density", "the water density");
  prop.wake_fraction = r.wake.value_or(0);
  prop.thrust_deduction = r.thrust_deduction.value_or(0);
  prop.water_density = r.rho.value_or(1);
  for (const Coef c : {Coef::X0, Coef::XU, Coef::XUU, Coef::XUUU})
    if (r.given.count(monomial_of(c)))
      d.add(0, std::string("coefficients.") + std::string(coefficient_name(c)),
            "given, but the X coefficients are fitted from [resistance] and [open_water]; remove one of the two");
  abkowitz_data(r).propulsion = prop;
}

/// [rudder] (docs/propulsion-forms.md section 2).
void read_rudder(Reader& r) {
  Section s = section(r.d, r.top, r.root, "rudder", false);
  if (!s.present()) return;
  ShipData& ship = r.out.ship;
  const std::string inflow = s.choice("inflow", false, {"ship", "slipstream"}).value_or("ship");
  if (inflow == "ship") {
    for (const char* k : {"area", "position", "slipstream_factor", "thrust_coefficient", "hull_holds_approach_rudder", "asymmetry"})
      if (s.node(k, false, "")) r.d.add(s.key_line(k), s.key(k), "only allowed with inflow = \"slipstream\"");
    s.finish();
    return;
  }
  SlipstreamForm f;
  f.rudder.rudder_area = s.quantity("area", Dimension::Area, true).value_or(0);
  f.rudder.rudder_position = s.quantity("position", Dimension::Length, true).value_or(0);
  f.rudder.slipstream_factor = s.number("slipstream_factor", true).value_or(1);
  f.thrust_coefficient = s.number("thrust_coefficient", false);
  if (auto held = s.boolean("hull_holds_approach_rudder", false)) f.hull_holds_approach_rudder = *held;
  if (const auto a = s.choice("asymmetry", false, {"plain", "induced_velocity"})) f.induced_velocity_asymmetry = *a == "induced_velocity";
  f.rudder.propeller_diameter = ship.particulars.propeller_diameter.value_or(0);
  f.rudder.wake_fraction = r.wake.value_or(0);
  f.rudder.water_density = r.rho.value_or(0);
  auto needed = [&](bool have, const std::string& key, const char* what) {
    if (!have && !r.d.key_lines.count(key)) r.d.add(0, key, std::string("missing; the rudder's slipstream inflow needs ") + what);
  };
  needed(ship.particulars.propeller_diameter.has_value(), "propeller.diameter", "the propeller diameter D");
  needed(r.wake.has_value(), "propeller.wake_fraction", "the wake fraction w");
  needed(r.rho.has_value(), "particulars.water_density", "the water density");
  abkowitz_data(r).forms.slipstream = f;
  s.finish();
}

}  // namespace shipman::ship_reader
