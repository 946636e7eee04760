// The ship-file loader (docs/ship-file.md): one function per section reads its keys into
// ShipData with their types and units (io/toml_reader.hpp); the physical checks are the
// library's (shipman/model/validate.hpp), run on what was read and placed at the line of
// their key. Every problem of the file is reported at once.

#include "shipman/core/provenance.hpp"
#include "shipman/io/ship_file.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "io/stopping_tables.hpp"
#include "io/mmg_tables.hpp"
#include "io/toml_path.hpp"
#include "io/toml_reader.hpp"
#include "io/toml_text.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/names.hpp"
#include "shipman/model/published_ranges.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/prediction/validate.hpp"

namespace shipman {
namespace {

using toml_reader::Problems;
using toml_reader::section;
using toml_reader::Section;
using toml_text::line_of;
using units::Dimension;

/// "a.b[2].c" -> "a.b[2]" -> "a.b" -> "a"; "" after the last part.
std::string parent_key(const std::string& key) {
  const std::size_t cut = key.find_last_of(".[");
  return cut == std::string::npos ? "" : key.substr(0, cut);
}

/// The line of `key`, or of the nearest enclosing key read from the file; 0 when none.
int line_for(const std::map<std::string, int>& key_lines, std::string key) {
  for (; !key.empty(); key = parent_key(key))
    if (auto it = key_lines.find(key); it != key_lines.end()) return it->second;
  return 0;
}

/// Whether `problems` already has one about `key`, an element of it or a table holding it.
bool reported(const std::vector<InputProblem>& problems, const std::string& key) {
  return std::any_of(problems.begin(), problems.end(), [&](const InputProblem& p) {
    if (p.key.empty()) return false;
    for (std::string k = key; !k.empty(); k = parent_key(k))
      if (p.key == k) return true;
    return p.key.compare(0, key.size(), key) == 0 && (p.key.size() == key.size() || p.key[key.size()] == '[');
  });
}

std::vector<std::string> coefficient_names() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < kCoefficientCount; ++i)
    names.emplace_back(coefficient_name(static_cast<Coef>(i)));
  return names;
}

/// Plausible-but-suspicious coefficients: warnings, not errors (docs/bad-input.md).
void plausibility_warnings(Problems& dg, const Section& s, const Coefficients& c, const std::set<Monomial>& given,
                           const RigidBody& rigid_body, double scale) {
  auto present = [&](Coef k) { return given.count(monomial_of(k)) > 0; };
  for (const ImplausibleMagnitude& w : implausible_magnitudes(c, rigid_body))
    dg.warn(s.key_line(monomial_name(w.monomial)), s.key(monomial_name(w.monomial)),
            magnitude_warning(w, scale));
  // Signs every conventional hull with a stern rudder has, in docs/conventions.md's axes.
  struct Sign {
    Coef k;
    int sign;
    const char* why;
  };
  for (const Sign& g : {Sign{Coef::YV, -1, "sway damping: a drifting hull is pushed back"},
                        Sign{Coef::NR, -1, "yaw damping: a turning hull is slowed"},
                        Sign{Coef::YD, 1, "a port rudder angle (+) pushes the stern to starboard (+Y)"},
                        Sign{Coef::ND, -1, "a port rudder angle (+) turns the bow to port (-N)"},
                        Sign{Coef::XU, -1, "surge damping: the resistance grows with speed"}}) {
    if (!present(g.k) || c[g.k] == 0 || (c[g.k] > 0) == (g.sign > 0)) continue;
    dg.warn(s.key_line(coefficient_name(g.k)), s.key(coefficient_name(g.k)),
            fmt::format("{} {} 0 is unusual ({}); in published sets it is {}; a sign typed wrong makes "
                        "the prediction nonsense",
                        coefficient_name(g.k), g.sign < 0 ? ">" : "<", g.why, g.sign < 0 ? "negative" : "positive"));
  }
}

/// What the sections read, shared between them.
struct Reader {
  Reader(const toml::table& table, Problems& problems) : root(table), d(problems), top(problems, &table, "", 1) {}
  const toml::table& root;
  Problems& d;
  Section top;  ///< the file's top level: knows every section read
  ShipFile out;
  std::optional<double> rho, wake, thrust_deduction;  ///< kept for the X fit
  double scale = 1.0;       ///< model.coefficient_scale
  std::set<Monomial> given; ///< coefficients present in the file
  std::map<Monomial, std::string> written_as;  ///< each coefficient's identifier as written
  std::string speed_unit, power_unit;  ///< of the EHP table
  bool mmg = false;         ///< `[model] type = "mmg"`
};

void read_ship(Reader& r) {
  Section s = section(r.d, r.top, r.root, "ship", true);
  ShipData& ship = r.out.ship;
  ship.title = s.string("title", true).value_or("");
  ship.identification = s.string("identification", false).value_or("");
  if (const auto units = s.choice("report_units", false, names_of<DisplayUnits>()))
    ship.display = *parse_name<DisplayUnits>(*units);
  s.finish();
}

void read_particulars(Reader& r) {
  Section s = section(r.d, r.top, r.root, "particulars", true);
  Particulars& pp = r.out.ship.particulars;
  pp.length_between_perpendiculars = s.quantity("length_between_perpendiculars", Dimension::Length, true).value_or(0);
  pp.length_waterline = s.quantity("length_waterline", Dimension::Length, false);
  pp.beam = s.quantity("beam", Dimension::Length, false);
  pp.draft_forward = s.quantity("draft_forward", Dimension::Length, false);
  pp.draft_aft = s.quantity("draft_aft", Dimension::Length, false);
  pp.lcg = s.quantity("lcg", Dimension::Length, false);
  pp.radius_of_gyration = s.quantity("radius_of_gyration", Dimension::Length, false);
  pp.displacement = s.quantity("displacement", Dimension::Mass, false);
  r.rho = s.quantity("water_density", Dimension::Density, false);
  s.finish();
}

void read_propeller(Reader& r) {
  Section s = section(r.d, r.top, r.root, "propeller", false);
  Particulars& pp = r.out.ship.particulars;
  if (auto c = s.number("count", false, "a whole number >= 1")) {
    if (*c < 1 || *c > 16 || std::floor(*c) != *c)
      r.d.add(s.key_line("count"), s.key("count"), fmt::format("expected a whole number from 1 to 16, found {}", *c));
    else
      pp.propeller_count = static_cast<int>(*c);
  }
  pp.propeller_diameter = s.quantity("diameter", Dimension::Length, false);
  pp.pitch_ratio = s.number("pitch_ratio", false);
  pp.area_ratio = s.number("area_ratio", false);
  r.wake = s.number("wake_fraction", false);
  r.thrust_deduction = s.number("thrust_deduction", false);
  s.finish();
}

void read_approach(Reader& r) {
  Section s = section(r.d, r.top, r.root, "approach", true);
  r.out.ship.approach_speed = s.quantity("speed", Dimension::Speed, true).value_or(0);
  s.finish();
}

void read_steering(Reader& r) {
  Section s = section(r.d, r.top, r.root, "steering", true);
  SteeringGear& g = r.out.ship.steering;
  // A value that cannot be read gets a harmless stand-in: its problem is reported already.
  g.rate = s.quantity("rate", Dimension::AngularRate, true).value_or(1);
  g.time_lag = s.quantity("time_lag", Dimension::Time, false).value_or(0);
  g.max_angle = s.quantity("max_angle", Dimension::Angle, true).value_or(1);
  if (const auto model = s.choice("model", false, names_of<SteeringModel>())) g.model = *parse_name<SteeringModel>(*model);
  if (auto T = s.quantity("servo_time_constant", Dimension::Time, false)) {
    if (g.model != SteeringModel::Servo)
      r.d.add(s.key_line("servo_time_constant"), s.key("servo_time_constant"), "only allowed with model = \"servo\"");
    g.servo_time_constant = *T;
  }
  s.finish();
}

void read_model(Reader& r) {
  Section s = section(r.d, r.top, r.root, "model", false);
  ShipData& ship = r.out.ship;
  r.mmg = s.choice("type", false, {"abkowitz", "mmg"}).value_or("abkowitz") == "mmg";
  if (r.mmg) {
    // The MMG model's parameters are its own (docs/mmg.md): the Abkowitz keys mean nothing to it.
    for (const char* k : {"speed_scaling", "coefficient_scale", "rigid_body", "mass_prime", "xg_prime", "iz_prime"})
      if (s.node(k, false, ""))
        r.d.add(s.key_line(k), s.key(k), "only for the Abkowitz model; with type = \"mmg\" the [mmg] tables give the ship");
    if (const auto initial = s.choice("initial_condition", false, names_of<InitialCondition>()))
      ship.initial_condition = *parse_name<InitialCondition>(*initial);
    s.finish();
    return;
  }
  if (const auto scaling = s.choice("speed_scaling", false, names_of<SpeedScaling>()))
    ship.scaling = *parse_name<SpeedScaling>(*scaling);
  if (auto sc = s.number("coefficient_scale", false)) {
    if (!(*sc > 0))
      r.d.add(s.key_line("coefficient_scale"), s.key("coefficient_scale"), fmt::format("must be positive, found {}", *sc));
    else r.scale = *sc;
  }
  if (const auto rb = s.choice("rigid_body", false, names_of<RigidBodyTerms>()))
    ship.rigid_body.terms = *parse_name<RigidBodyTerms>(*rb);
  if (auto m = s.number("mass_prime", false)) ship.rigid_body.mass = *m * r.scale;
  if (auto xg = s.number("xg_prime", false)) ship.rigid_body.xg = *xg;  // a ratio of lengths: not scaled
  if (auto iz = s.number("iz_prime", false)) ship.iz_prime = ship.rigid_body.iz = *iz * r.scale;
  if (ship.scaling == SpeedScaling::TotalSpeed && ship.rigid_body.terms == RigidBodyTerms::Included &&
      !ship.rigid_body.mass)
    r.d.warn(s.key_line("speed_scaling"), s.key("speed_scaling"),
             "the coefficients include the rigid body (model.rigid_body = \"included\") and model.mass_prime is not "
             "given: the centripetal terms held by YR and NR act with the total speed U instead of u (docs/model.md "
             "section 3.3); give model.mass_prime (and xg_prime) to make them exact");
  if (const auto initial = s.choice("initial_condition", false, names_of<InitialCondition>()))
    ship.initial_condition = *parse_name<InitialCondition>(*initial);
  s.finish();
}

/// `[model] type = "mmg"`: the [mmg] tables instead of the Abkowitz ones.
void read_mmg(Reader& r) {
  for (const char* table : {"coefficients", "propulsion", "resistance", "open_water", "power_plant", "rudder", "propeller"}) {
    r.top.allow(table);
    if (const toml::node* n = r.root.get(table))
      r.d.add(line_of(*n), table,
              fmt::format("[{}] belongs to the Abkowitz model; with [model] type = \"mmg\" the ship is given by "
                          "[mmg], [mmg.hull], [mmg.propeller] and [mmg.rudder] (docs/ship-file.md section 6)",
                          table));
  }
  ShipData& ship = r.out.ship;
  ship.mmg = read_mmg_tables(r.d, r.top, r.root, r.rho);
  ship.particulars.propeller_diameter = ship.mmg->propeller.diameter;  // printed on page 1
}

/// The hint for an identifier that names no monomial: the same letters as a valid
/// identifier first (another case, another order), else the nearest 1965 identifier.
std::string identifier_hint(const std::string& key) {
  std::string upper = key;
  for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  if (upper != key && parse_identifier(upper).monomial) return fmt::format(" (did you mean \"{}\"?)", upper);
  // A stray letter among the variables ("YVVRQ"): the term its variables name, in the
  // order written, before any other spelling (YVVV is nearer "YVVRQ" but another term).
  // Letters of DOT point to the mass terms instead.
  const bool dot_like = upper.find_first_of("OT") != std::string::npos;
  if (!dot_like && upper.size() > 1 && (upper[0] == 'X' || upper[0] == 'Y' || upper[0] == 'N')) {
    std::string kept(1, upper[0]);
    for (std::size_t i = 1; i < upper.size(); ++i)
      if (std::string_view("UVRD0").find(upper[i]) != std::string_view::npos) kept += upper[i];
    if (kept.size() > 1 && parse_identifier(kept).monomial) return fmt::format(" (did you mean \"{}\"?)", kept);
  }
  return toml_text::suggestion(key, coefficient_names());
}

void read_coefficients(Reader& r) {
  Section s = section(r.d, r.top, r.root, "coefficients", true);
  Coefficients& c = r.out.ship.coefficients;
  const toml::table* table = s.present() ? r.root["coefficients"].as_table() : nullptr;
  // In file order, so that the problems are too.
  std::vector<std::pair<int, std::string>> keys;
  if (table)
    for (auto&& [k, n] : *table) keys.emplace_back(static_cast<int>(k.source().begin.line), std::string(k.str()));
  std::sort(keys.begin(), keys.end());
  std::map<Monomial, std::pair<std::string, int>> first_written;
  for (const auto& [line, key] : keys) {
    s.allow(key);
    const ParsedIdentifier id = parse_identifier(key);
    if (!id.monomial) {
      // A known kind of mistake is explained; a misspelling gets the nearest identifier.
      const std::string hint = id.problem.starts_with("degree") ? "" : identifier_hint(key);
      r.d.add(line, s.key(key), hint.empty() ? fmt::format("unknown key: {}", id.problem) : "unknown key" + hint);
      continue;
    }
    const Monomial& m = *id.monomial;
    if (const auto seen = first_written.find(m); seen != first_written.end()) {
      r.d.add(line, s.key(key),
              fmt::format("{} (line {}) and {} (line {}) are the same term, {} times {}; give it once",
                          seen->second.first, seen->second.second, key, line, m.equation, monomial_text(m)));
      continue;
    }
    first_written[m] = {key, line};
    if (auto v = s.number(key, false)) {
      c.at(m) = *v * r.scale;
      r.given.insert(m);
      r.written_as[m] = key;
      const std::string canonical = "coefficients." + monomial_name(m);
      if (canonical != s.key(key)) r.d.key_lines[canonical] = line;
    }
  }
  s.finish();
  if (!s.present()) return;
  for (const Coef k : {Coef::XUDOT, Coef::YVDOT, Coef::NRDOT})
    if (!r.given.count(monomial_of(k)))
      r.d.add(s.line(), s.key(coefficient_name(k)), "missing; the mass matrix needs it (a positive number)");
  plausibility_warnings(r.d, s, c, r.given, r.out.ship.rigid_body, r.scale);
}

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

/// [resistance], [open_water], [power_plant]: the data of the X-coefficient fit.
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
  ship.forms.thrust_polynomial = p;
  ship.forms.revolutions_law = law;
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
  r.out.ship.propulsion = prop;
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
  ship.forms.slipstream = f;
  s.finish();
}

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

/// The library's checks of what was read (shipman/model/validate.hpp), placed at the line
/// of their key; a key whose value could not be read has had its message already.
void check_with_library(Reader& r) {
  Problems& d = r.d;
  WrittenAs written;
  written.text = d.written;
  written.coefficient_scale = r.scale;
  written.ehp_speed_unit = r.speed_unit;
  written.ehp_power_unit = r.power_unit;
  const ShipData& ship = r.out.ship;
  std::vector<InputProblem> found = validate(ship, written);
  if (!ship.propulsion && !ship.mmg) {
    // w, t and rho serve the X fit only; they are checked all the same.
    ShipData probe;
    probe.propulsion = PropulsionData{};
    probe.propulsion->wake_fraction = r.wake.value_or(0);
    probe.propulsion->thrust_deduction = r.thrust_deduction.value_or(0);
    probe.propulsion->water_density = r.rho.value_or(1);
    for (const InputProblem& p : validate(probe, written))
      if (p.key == "propeller.wake_fraction" || p.key == "propeller.thrust_deduction" || p.key == "particulars.water_density")
        found.push_back(p);
  }
  const std::vector<InputProblem> maneuvers = validate(r.out.maneuvers, ship);
  found.insert(found.end(), maneuvers.begin(), maneuvers.end());
  const std::vector<InputProblem> before = d.list();
  for (const InputProblem& p : found)
    if (!reported(before, p.key)) d.add(line_for(d.key_lines, p.key), p.key, p.message);
}

}  // namespace

InputError with_lines(const InputError& e, const ShipFile& file) {
  std::vector<InputProblem> problems = e.problems();
  for (auto& p : problems) {
    const auto set = std::find_if(file.set_keys.rbegin(), file.set_keys.rend(),
                                  [&](const auto& s) { return toml_path::key_covers(s.first, p.key); });
    if (set != file.set_keys.rend()) {
      p.file = set->second;
      p.line = 0;
    } else if (p.line == 0) {
      p.line = line_for(file.key_lines, p.key);
    }
  }
  return InputError(problems);
}

ShipFile parse_ship_file(std::string_view text, const std::string& name) {
  Problems d(name);
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    d.add(static_cast<int>(e.source().begin.line), "", std::string("not valid TOML: ") + std::string(e.description()));
    d.throw_if_any();
  }
  Reader r(root, d);
  read_ship(r);
  read_particulars(r);
  read_model(r);
  if (!r.mmg) read_propeller(r);  // an MMG ship gives its propeller in [mmg.propeller]
  read_approach(r);
  read_steering(r);
  if (r.mmg) {
    read_mmg(r);
  } else {
    if (const toml::node* n = r.root.get("mmg"))
      r.d.add(line_of(*n), "mmg", "the [mmg] tables need [model] type = \"mmg\" (the default is the Abkowitz model)");
    r.top.allow("mmg");
    read_coefficients(r);
    read_propulsion(r);
    read_rudder(r);
  }
  read_maneuvers(r);
  r.out.ship.stopping = read_stopping_tables(r.d, r.top, r.root, {&r.out.ship, r.rho, r.wake, r.thrust_deduction});
  r.top.finish();
  check_with_library(r);
  d.throw_if_any();
  r.out.warnings = d.warnings();
  r.out.key_lines = d.key_lines;
  return std::move(r.out);
}

ShipFile load_ship_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError({{path.string(), 0, "", "cannot open the ship file (does it exist and is it readable?)"}});
  std::ostringstream text;
  text << in.rdbuf();
  ShipFile file = parse_ship_file(text.str(), path.string());
  file.sha256 = sha256_hex(text.str());
  return file;
}

}  // namespace shipman
