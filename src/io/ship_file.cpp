#include "shipman/io/ship_file.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "io/toml_text.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/names.hpp"
#include "shipman/model/validate.hpp"

namespace shipman {
namespace {

using units::Dimension;

using toml_text::line_of;
using toml_text::suggestion;
using toml_text::type_name;

/// Collects problems for one file.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file) : file_(std::move(file)) {}
  void error(int line, std::string key, std::string message) {
    problems_.push_back({file_, line, std::move(key), std::move(message)});
  }
  void warn(int line, const std::string& key, const std::string& message) {
    warnings_.push_back(format_problem({file_, line, key, message}));
  }
  bool ok() const { return problems_.empty(); }
  void throw_if_any() {
    if (!problems_.empty()) throw InputError(problems_);
  }
  const std::string& file() const { return file_; }
  const std::vector<InputProblem>& problems() const { return problems_; }
  std::vector<std::string> warnings_;
  std::map<std::string, int> key_lines_;
  WrittenAs written_;  ///< quantities as typed, for the library's messages

 private:
  std::string file_;
  std::vector<InputProblem> problems_;
};

/// The largest magnitude of each coefficient in the two published MARINER sets (the 1965
/// report's, shared/spec/reference/mariner_coefficients.csv, and the Hy-5 set,
/// mariner_hy5.csv), in units of 1e-5: a yardstick for "far outside published sets".
constexpr std::pair<Coef, double> kPublishedMagnitude[] = {
    {Coef::XUDOT, 840}, {Coef::XU, 184}, {Coef::XUU, 110}, {Coef::XUUU, 215}, {Coef::XVV, 899},
    {Coef::XRR, 18}, {Coef::XDD, 95}, {Coef::XVR, 798}, {Coef::XVD, 93.2}, {Coef::YVDOT, 1546},
    {Coef::YRDOT, 9}, {Coef::YV, 1160.4}, {Coef::YVVV, 8078.2}, {Coef::YVDD, 4}, {Coef::YR, 499},
    {Coef::YRVV, 15356}, {Coef::YD, 278}, {Coef::YDDD, 90}, {Coef::YDVV, 1190}, {Coef::YDU, 556},
    {Coef::Y0, 4}, {Coef::Y0U, 8}, {Coef::NVDOT, 23}, {Coef::NRDOT, 83}, {Coef::NV, 264},
    {Coef::NVVV, 1636.1}, {Coef::NVDD, 13}, {Coef::NR, 166}, {Coef::NRVV, 5483}, {Coef::ND, 139},
    {Coef::NDDD, 45}, {Coef::NDVV, 489}, {Coef::NDU, 278}, {Coef::N0, 3}, {Coef::N0U, 6},
    {Coef::XDDU, 190}, {Coef::XVDU, 93}, {Coef::YVU, 1160}, {Coef::YRU, 499}, {Coef::YDUU, 278},
    {Coef::Y0UU, 4}, {Coef::NVU, 264}, {Coef::NRU, 166}, {Coef::NDUU, 139}, {Coef::N0UU, 3},
};
/// Published sets are compared by magnitude; beyond this factor a value is suspicious.
constexpr double kPlausibleFactor = 10;

/// Reads the keys of one table, remembering which were asked for, so that `finish`
/// reports every other key as unknown (with the nearest known key).
class Section {
 public:
  Section(Diagnostics& d, const toml::table* table, std::string name, int line)
      : d_(d), table_(table), name_(std::move(name)), line_(line) {
    if (table_ && !name_.empty()) d_.key_lines_[name_] = line_;
  }

  bool present() const { return table_ != nullptr; }
  int line() const { return line_; }
  /// The line of key `k` when it is in the file, else the section's line.
  int key_line(std::string_view k) const {
    const auto it = d_.key_lines_.find(key(k));
    return it == d_.key_lines_.end() ? line_ : it->second;
  }
  std::string key(std::string_view k) const { return name_.empty() ? std::string(k) : name_ + "." + std::string(k); }

  const toml::node* node(std::string_view k, bool required, std::string_view expected) {
    known_.emplace_back(k);
    const toml::node* n = table_ ? table_->get(k) : nullptr;
    if (n) d_.key_lines_[key(k)] = line_of(*n);
    if (!n && required)
      d_.error(line_, key(k), fmt::format("missing; expected {}", expected));
    return n;
  }

  std::optional<double> number(std::string_view k, bool required, std::string_view expected = "a number") {
    const toml::node* n = node(k, required, expected);
    if (!n) return std::nullopt;
    if (!n->is_number()) {
      d_.error(line_of(*n), key(k), fmt::format("expected {}, found {}", expected, type_name(*n)));
      return std::nullopt;
    }
    const double v = n->value<double>().value();
    if (!std::isfinite(v)) {
      d_.error(line_of(*n), key(k), fmt::format("expected a finite number, found {}", v));
      return std::nullopt;
    }
    return v;
  }

  std::optional<std::string> string(std::string_view k, bool required, std::string_view expected = "a string") {
    const toml::node* n = node(k, required, expected);
    if (!n) return std::nullopt;
    if (!n->is_string()) {
      d_.error(line_of(*n), key(k), fmt::format("expected {}, found {}", expected, type_name(*n)));
      return std::nullopt;
    }
    return n->value<std::string>();
  }

  std::optional<bool> boolean(std::string_view k, bool required) {
    const toml::node* n = node(k, required, "true or false");
    if (!n) return std::nullopt;
    if (!n->is_boolean()) {
      d_.error(line_of(*n), key(k), fmt::format("expected true or false, found {}", type_name(*n)));
      return std::nullopt;
    }
    return n->value<bool>();
  }

  /// One of `choices`.
  std::optional<std::string> choice(std::string_view k, bool required, const std::vector<std::string>& choices) {
    std::string expected = "one of";
    for (const auto& c : choices) expected += " \"" + c + "\"";
    const auto s = string(k, required, expected);
    if (!s) return std::nullopt;
    if (std::find(choices.begin(), choices.end(), *s) == choices.end()) {
      d_.error(line_of(*table_->get(k)), key(k),
               fmt::format("expected {}, found \"{}\"{}", expected, *s, suggestion(*s, choices)));
      return std::nullopt;
    }
    return s;
  }

  /// A quantity written as "VALUE UNIT", e.g. "528.0 ft"; returned in SI.
  std::optional<double> quantity(std::string_view k, Dimension dim, bool required) {
    const std::string expected =
        fmt::format("{} {} written as \"VALUE UNIT\" with UNIT one of {}",
                    units::dimension_name(dim)[0] == 'a' ? "an" : "a", units::dimension_name(dim),
                    units::known_units(dim));
    const toml::node* n = node(k, required, expected);
    if (!n) return std::nullopt;
    if (!n->is_string()) {
      d_.error(line_of(*n), key(k),
               fmt::format("expected {}, found {}{}", expected, type_name(*n),
                           n->is_number() ? " (the unit is missing)" : ""));
      return std::nullopt;
    }
    const std::string text = *n->value<std::string>();
    raw_[std::string(k)] = text;
    d_.written_.text[key(k)] = text;
    std::istringstream in(text);
    double value = 0;
    std::string unit, rest;
    if (!(in >> value)) {
      d_.error(line_of(*n), key(k), fmt::format("expected {}, found \"{}\" (no number)", expected, text));
      return std::nullopt;
    }
    in >> unit >> rest;
    if (!std::isfinite(value)) {
      d_.error(line_of(*n), key(k), fmt::format("expected a finite value, found \"{}\"", text));
      return std::nullopt;
    }
    if (unit.empty() || !rest.empty()) {
      d_.error(line_of(*n), key(k),
               fmt::format("expected {}, found \"{}\"{}", expected, text, unit.empty() ? " (the unit is missing)" : ""));
      return std::nullopt;
    }
    const auto factor = units::to_si(dim, unit);
    if (!factor) {
      d_.error(line_of(*n), key(k),
               fmt::format("unknown {} unit \"{}\"; expected one of {}", units::dimension_name(dim), unit,
                           units::known_units(dim)));
      return std::nullopt;
    }
    return value * *factor;
  }

  /// An array of finite numbers.
  std::optional<std::vector<double>> numbers(std::string_view k, bool required) {
    const toml::node* n = node(k, required, "an array of numbers");
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a) {
      d_.error(line_of(*n), key(k), fmt::format("expected an array of numbers, found {}", type_name(*n)));
      return std::nullopt;
    }
    std::vector<double> out;
    bool good = true;
    for (std::size_t i = 0; i < a->size(); ++i) {
      const toml::node& e = *a->get(i);
      const auto v = e.value<double>();
      if (!e.is_number() || !v || !std::isfinite(*v)) {
        d_.error(line_of(e), fmt::format("{}[{}]", key(k), i),
                 fmt::format("expected a finite number, found {}", type_name(e)));
        good = false;
        continue;
      }
      out.push_back(*v);
    }
    if (!good) return std::nullopt;
    return out;
  }

  /// Reports the keys of the table that nobody asked for.
  void finish() {
    if (!table_) return;
    for (auto&& [k, n] : *table_) {
      if (std::find(known_.begin(), known_.end(), k.str()) != known_.end()) continue;
      d_.error(static_cast<int>(k.source().begin.line), key(k.str()),
               fmt::format("unknown key{}", suggestion(k.str(), known_)));
    }
  }

  /// Marks `k` as known without reading it (read elsewhere).
  void allow(std::string_view k) { known_.emplace_back(k); }
  /// The text of a quantity as written in the file ("-528.0 ft"), for messages.
  std::string raw(std::string_view k) const {
    auto it = raw_.find(std::string(k));
    return it == raw_.end() ? std::string() : it->second;
  }

 private:
  Diagnostics& d_;
  const toml::table* table_;
  std::string name_;
  int line_;
  std::vector<std::string> known_;
  std::map<std::string, std::string> raw_;
};

Section section(Diagnostics& d, Section& parent, const toml::table& root, std::string_view name,
                bool required) {
  parent.allow(name);
  const toml::node* n = root.get(name);
  if (!n) {
    if (required) d.error(0, std::string(name), "missing section [" + std::string(name) + "]");
    return Section(d, nullptr, std::string(name), 0);
  }
  if (!n->is_table()) {
    d.error(line_of(*n), std::string(name), fmt::format("expected a table [{}], found {}", name, type_name(*n)));
    return Section(d, nullptr, std::string(name), line_of(*n));
  }
  return Section(d, n->as_table(), std::string(name), line_of(*n));
}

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

ShipFile parse(const toml::table& root, Diagnostics& d) {
  ShipFile out;
  ShipData& ship = out.ship;
  Section top(d, &root, "", 1);

  // [ship]
  {
    Section s = section(d, top, root, "ship", true);
    ship.title = s.string("title", true).value_or("");
    ship.identification = s.string("identification", false).value_or("");
    const auto units = s.choice("report_units", false, {"imperial", "si"});
    ship.display.imperial = units.value_or("si") == "imperial";
    s.finish();
  }
  // [particulars]
  auto& pp = ship.particulars;
  std::optional<double> rho;
  {
    Section s = section(d, top, root, "particulars", true);
    const auto lbp = s.quantity("length_between_perpendiculars", Dimension::Length, true);
    pp.length_between_perpendiculars = lbp.value_or(0);
    pp.length_waterline = s.quantity("length_waterline", Dimension::Length, false);
    pp.beam = s.quantity("beam", Dimension::Length, false);
    pp.draft_forward = s.quantity("draft_forward", Dimension::Length, false);
    pp.draft_aft = s.quantity("draft_aft", Dimension::Length, false);
    pp.lcg = s.quantity("lcg", Dimension::Length, false);
    pp.radius_of_gyration = s.quantity("radius_of_gyration", Dimension::Length, false);
    pp.displacement = s.quantity("displacement", Dimension::Mass, false);
    rho = s.quantity("water_density", Dimension::Density, false);
    s.finish();
  }
  // [propeller]
  std::optional<double> wake, thrust_deduction;
  {
    Section s = section(d, top, root, "propeller", false);
    if (auto c = s.number("count", false, "a whole number >= 1")) {
      if (*c < 1 || std::floor(*c) != *c) d.error(s.key_line("count"), s.key("count"), fmt::format("expected a whole number >= 1, found {}", *c));
      pp.propeller_count = static_cast<int>(*c);
    }
    pp.propeller_diameter = s.quantity("diameter", Dimension::Length, false);
    pp.pitch_ratio = s.number("pitch_ratio", false);
    pp.area_ratio = s.number("area_ratio", false);
    wake = s.number("wake_fraction", false);
    thrust_deduction = s.number("thrust_deduction", false);
    s.finish();
  }
  // [approach]
  {
    Section s = section(d, top, root, "approach", true);
    const auto u0 = s.quantity("speed", Dimension::Speed, true);
    ship.approach_speed = u0.value_or(0);
    s.finish();
  }
  // [steering]
  {
    Section s = section(d, top, root, "steering", true);
    const auto rate = s.quantity("rate", Dimension::AngularRate, true);
    const auto lag = s.quantity("time_lag", Dimension::Time, false);
    const auto max_angle = s.quantity("max_angle", Dimension::Angle, true);
    ship.steering = {rate.value_or(1), lag.value_or(0), max_angle.value_or(1)};
    const auto model = s.choice("model", false, names_of<SteeringModel>());
    if (model) ship.steering.model = *parse_name<SteeringModel>(*model);
    if (auto T = s.quantity("servo_time_constant", Dimension::Time, false)) {
      if (ship.steering.model != SteeringModel::Servo)
        d.error(s.key_line("servo_time_constant"), s.key("servo_time_constant"), "only allowed with model = \"servo\"");
      ship.steering.servo_time_constant = *T;
    }
    s.finish();
  }
  // [model]
  double scale = 1.0;
  {
    Section s = section(d, top, root, "model", false);
    if (const auto scaling = s.choice("speed_scaling", false, names_of<SpeedScaling>()))
      ship.scaling = *parse_name<SpeedScaling>(*scaling);
    if (auto sc = s.number("coefficient_scale", false)) {
      if (!(*sc > 0)) d.error(s.key_line("coefficient_scale"), s.key("coefficient_scale"), fmt::format("must be positive, found {}", *sc));
      else scale = *sc;
    }
    if (auto iz = s.number("iz_prime", false)) ship.iz_prime = *iz;
    if (const auto initial = s.choice("initial_condition", false, names_of<InitialCondition>()))
      ship.initial_condition = *parse_name<InitialCondition>(*initial);
    s.finish();
  }
  if (ship.iz_prime) *ship.iz_prime *= scale;
  d.written_.coefficient_scale = scale;
  // [coefficients]
  std::set<Coef> given;
  // Plausible-but-suspicious coefficients: warnings, not errors (docs/bad-input.md).
  auto plausibility_warnings = [](Diagnostics& dg, Section& s, const Coefficients& c, const std::set<Coef>& present) {
    auto in_file = [&](Coef k) { return fmt::format("{}", c[k] * 1e5); };
    for (const auto& [k, magnitude] : kPublishedMagnitude) {
      if (!present.count(k)) continue;
      const double value = std::abs(c[k]) * 1e5;
      if (value > kPlausibleFactor * magnitude)
        dg.warn(s.key_line(coefficient_name(k)), s.key(coefficient_name(k)),
                fmt::format("{}e-5 is more than {:g} times the largest magnitude in the published MARINER sets "
                            "({:g}e-5); check the scale (model.coefficient_scale) and the units it was typed in",
                            in_file(k), kPlausibleFactor, magnitude));
    }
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
      if (!present.count(g.k) || c[g.k] == 0 || (c[g.k] > 0) == (g.sign > 0)) continue;
      dg.warn(s.key_line(coefficient_name(g.k)), s.key(coefficient_name(g.k)),
              fmt::format("{} {} 0 is unusual ({}); in published sets it is {}; a sign typed wrong makes "
                          "the prediction nonsense",
                          coefficient_name(g.k), g.sign < 0 ? ">" : "<", g.why, g.sign < 0 ? "negative" : "positive"));
    }
  };
  {
    Section s = section(d, top, root, "coefficients", true);
    const auto names = coefficient_names();
    for (const auto& name : names) {
      if (auto v = s.number(name, false)) {
        ship.coefficients[*coefficient_from_name(name)] = *v * scale;
        given.insert(*coefficient_from_name(name));
      }
    }
    s.finish();
    if (s.present()) {
      for (const Coef c : {Coef::XUDOT, Coef::YVDOT, Coef::NRDOT})
        if (!given.count(c))
          d.error(s.line(), s.key(coefficient_name(c)), "missing; the mass matrix needs it (a positive number)");
      plausibility_warnings(d, s, ship.coefficients, given);
    }
  }
  // [resistance], [open_water], [power_plant]: the X-coefficient fit.
  {
    Section res = section(d, top, root, "resistance", false);
    Section ow = section(d, top, root, "open_water", false);
    Section plant = section(d, top, root, "power_plant", false);
    if (res.present()) {
      PropulsionData prop;
      const auto su = res.choice("speed_unit", true, {"kn", "m/s", "ft/s"});
      const auto pu = res.choice("power_unit", true, {"hp", "kW", "W"});
      d.written_.ehp_speed_unit = su.value_or("");
      d.written_.ehp_power_unit = pu.value_or("");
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
      if (!ow.present()) d.error(0, "open_water", "missing section [open_water]; the X fit from [resistance] needs the propeller's KT and KQ");
      auto J = ow.numbers("J", true), KT = ow.numbers("KT", true), KQ = ow.numbers("KQ", true);
      if (auto m = ow.number("max_extrapolation", false, "a distance in J (>= 0)")) prop.max_extrapolation = *m;
      if (const auto method = ow.choice("interpolation", false, names_of<Interpolation>()))
        out.interpolation = parse_name<Interpolation>(*method);
      if (J && KT && KQ) {
        const std::size_t need = out.interpolation.value_or(Interpolation::QuarticInJ2) == Interpolation::QuarticInJ2 ? 5
                               : out.interpolation == Interpolation::Lagrange4 ? 4 : out.interpolation == Interpolation::Lagrange3 ? 3 : 2;
        if (J->size() < need)
          d.error(ow.key_line("J"), ow.key("J"), fmt::format("the {} interpolation needs at least {} points, found {}",
                                                      name_of(out.interpolation.value_or(Interpolation::QuarticInJ2)), need, J->size()));
        prop.open_water = {*J, *KT, *KQ};
      }
      ow.finish();
      const auto law = plant.choice("law", true, {"constant_rpm", "turbine", "diesel", "torque_exponent"});
      const auto exponent = plant.number("torque_exponent", false);
      if (law == "constant_rpm") prop.plant.constant_rpm = true;
      else if (law == "turbine") prop.plant.torque_exponent = -1;
      else if (law == "diesel") prop.plant.torque_exponent = 0;
      else if (law == "torque_exponent") {
        if (!exponent) d.error(plant.key_line("torque_exponent"), plant.key("torque_exponent"), "missing; law = \"torque_exponent\" needs the exponent TYPE (a number)");
        else if (*exponent < -5) prop.plant.constant_rpm = true;  // the report's convention
        else prop.plant.torque_exponent = *exponent;
      }
      if (exponent && law && *law != "torque_exponent")
        d.error(plant.key_line("torque_exponent"), plant.key("torque_exponent"), fmt::format("only allowed with law = \"torque_exponent\", found law = \"{}\"", *law));
      plant.finish();
      // Absent keys only: a key that is present but wrong has had its message already.
      auto needed = [&](bool have, const std::string& key, const char* what) {
        if (!have && !d.key_lines_.count(key)) d.error(0, key, std::string("missing; the X fit from [resistance] needs ") + what);
      };
      needed(wake.has_value(), "propeller.wake_fraction", "the wake fraction w");
      needed(thrust_deduction.has_value(), "propeller.thrust_deduction", "the thrust deduction t");
      needed(rho.has_value(), "particulars.water_density", "the water density");
      prop.wake_fraction = wake.value_or(0);
      prop.thrust_deduction = thrust_deduction.value_or(0);
      prop.water_density = rho.value_or(1);
      for (const Coef c : {Coef::X0, Coef::XU, Coef::XUU, Coef::XUUU})
        if (given.count(c))
          d.error(0, std::string("coefficients.") + std::string(coefficient_name(c)),
                  "given, but the X coefficients are fitted from [resistance] and [open_water]; remove one of the two");
      ship.propulsion = prop;
    } else {
      // w, t and rho serve the X fit only; they are checked all the same.
      ShipData probe;
      probe.propulsion = PropulsionData{};
      probe.propulsion->wake_fraction = wake.value_or(0);
      probe.propulsion->thrust_deduction = thrust_deduction.value_or(0);
      probe.propulsion->water_density = rho.value_or(1);
      for (const InputProblem& p : validate(probe, d.written_))
        if (p.key == "propeller.wake_fraction" || p.key == "propeller.thrust_deduction" || p.key == "particulars.water_density")
          d.error(line_for(d.key_lines_, p.key), p.key, p.message);
      if (ow.present()) d.error(ow.line(), "open_water", "given without [resistance]; the X fit needs both");
      if (plant.present()) d.error(plant.line(), "power_plant", "given without [resistance]; the X fit needs it");
      if (!given.count(Coef::XU))
        d.warn(0, "coefficients.XU", "not given and no [resistance] table to fit it from: the surge has no speed damping");
    }
  }
  // [maneuvers]
  {
    Section s = section(d, top, root, "maneuvers", false);
    out.maneuvers_given = s.present();
    PredictionSpec spec = out.maneuvers_given ? PredictionSpec{} : standard_1965_spec();
    const double max_deg = std::round(units::deg(ship.steering.max_angle) * 1e9) / 1e9;
    if (auto v = s.numbers("turning_parameter_rudder_deg", false))
      for (double a : *v) spec.turning_parameter_rudders.push_back(units::rad(a));
    if (auto v = s.numbers("turning_circle_rudder_deg", false))
      for (double a : *v) spec.turning_circle_rudders.push_back(units::rad(a));
    if (auto h = s.number("turning_heading_change_deg", false)) spec.turning_heading_change = units::rad(*h);
    if (auto imo = s.boolean("imo", false)) spec.imo = *imo;
    else if (out.maneuvers_given) spec.imo = true;
    if (auto v = s.numbers("pull_out_rudder_deg", false)) {
      spec.pull_out_rudders.clear();
      for (double a : *v) spec.pull_out_rudders.push_back(units::rad(a));
    }
    s.allow("zigzag");
    s.allow("spiral");
    s.allow("reverse_spiral");
    if (const toml::node* rn = s.present() ? root["maneuvers"].as_table()->get("reverse_spiral") : nullptr) {
      Section rs(d, rn->as_table(), "maneuvers.reverse_spiral", line_of(*rn));
      if (!rn->is_table()) d.error(line_of(*rn), "maneuvers.reverse_spiral", "expected a table [maneuvers.reverse_spiral]");
      ReverseSpiralSpec reverse;
      const auto from = rs.number("from_deg_s", true), to = rs.number("to_deg_s", true), step = rs.number("step_deg_s", true);
      if (from && to && step) {
        if (const std::string why = yaw_rate_sweep_problem(*from, *to, *step); !why.empty())
          d.error(rs.key_line("step_deg_s"), rs.key("step_deg_s"), why);
        else
          reverse.yaw_rates = yaw_rate_sweep(*from, *to, *step);
      }
      if (auto m = rs.number("max_time_s", false)) reverse.max_time = *m;
      if (auto kp = rs.number("gain_s", false)) reverse.kp = *kp;
      rs.finish();
      spec.reverse_spiral = reverse;
    }
    if (const toml::node* zn = s.present() ? root["maneuvers"].as_table()->get("zigzag") : nullptr) {
      const toml::array* arr = zn->as_array();
      if (!arr || !arr->is_array_of_tables()) {
        d.error(line_of(*zn), "maneuvers.zigzag", "expected [[maneuvers.zigzag]] tables");
      } else {
        for (std::size_t i = 0; i < arr->size(); ++i) {
          Section z(d, arr->get(i)->as_table(), fmt::format("maneuvers.zigzag[{}]", i), line_of(*arr->get(i)));
          ZigzagSpec spec_z;
          const auto rud = z.number("rudder_deg", true), hdg = z.number("heading_deg", true);
          const auto first = z.choice("first", false, {"starboard", "port"});
          const auto dur = z.number("duration_s", false);
          spec_z.rudder = units::rad(rud.value_or(0));
          spec_z.heading = units::rad(hdg.value_or(0));
          spec_z.first_side = first.value_or("starboard") == "port" ? 1 : -1;
          spec_z.duration = dur.value_or(550);
          spec.zigzags.push_back(spec_z);
          z.finish();
        }
      }
    }
    if (const toml::node* sn = s.present() ? root["maneuvers"].as_table()->get("spiral") : nullptr) {
      Section sp(d, sn->as_table(), "maneuvers.spiral", line_of(*sn));
      if (!sn->is_table()) d.error(line_of(*sn), "maneuvers.spiral", "expected a table [maneuvers.spiral]");
      SpiralSpec spiral;
      const auto dsm = sp.numbers("dsm_deg", true), dsmd = sp.numbers("dsmd_deg", true);
      if (dsm && dsm->size() != 4) d.error(sp.key_line("dsm_deg"), sp.key("dsm_deg"), fmt::format("expected 4 angles DSM1..DSM4, found {}", dsm->size()));
      if (dsmd && dsmd->size() != 3) d.error(sp.key_line("dsmd_deg"), sp.key("dsmd_deg"), fmt::format("expected 3 steps DSMD1..DSMD3, found {}", dsmd->size()));
      if (dsm && dsm->size() == 4)
        for (std::size_t i = 0; i < 4; ++i) spiral.dsm[i] = units::rad((*dsm)[i]);
      if (dsmd && dsmd->size() == 3)
        for (std::size_t i = 0; i < 3; ++i) spiral.dsmd[i] = units::rad((*dsmd)[i]);
      if (auto m = sp.number("max_step_time_s", false)) spiral.max_step_time = *m;
      sp.finish();
      spec.spiral = spiral;
    }
    s.finish();
    if (!out.maneuvers_given) {
      // The 1965 standard set, less what this ship's steering gear cannot do.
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
        d.warn(0, "maneuvers", fmt::format("the 1965 standard maneuvers exceed steering.max_angle = {} deg and were "
                                           "reduced; give a [maneuvers] section to choose them", max_deg));
    }
    out.maneuvers = spec;
  }
  top.finish();
  // The library's checks of what was read (shipman/model/validate.hpp), placed at the
  // line of their key; a key whose value could not be read has had its message already.
  for (const auto& list : {validate(ship, d.written_), validate(out.maneuvers, ship)})
    for (const InputProblem& p : list)
      if (!reported(d.problems(), p.key)) d.error(line_for(d.key_lines_, p.key), p.key, p.message);
  d.throw_if_any();
  out.warnings = d.warnings_;
  out.key_lines = d.key_lines_;
  return out;
}

}  // namespace

InputError with_lines(const InputError& e, const ShipFile& file) {
  std::vector<InputProblem> problems = e.problems();
  for (auto& p : problems)
    if (p.line == 0) p.line = line_for(file.key_lines, p.key);
  return InputError(problems);
}

ShipFile parse_ship_file(std::string_view text, const std::string& name) {
  Diagnostics d(name);
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    d.error(static_cast<int>(e.source().begin.line), "", std::string("not valid TOML: ") + std::string(e.description()));
    d.throw_if_any();
  }
  return parse(root, d);
}

ShipFile load_ship_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError({{path.string(), 0, "", "cannot open the ship file (does it exist and is it readable?)"}});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_ship_file(text.str(), path.string());
}

}  // namespace shipman
