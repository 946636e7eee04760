// The ship-file loader (docs/ship-file.md): one function per section reads its keys into
// ShipData with their types and units (io/toml_reader.hpp); the tables with a file of their
// own are read there (io/ship_reader.hpp: coefficients, propulsion and rudder, maneuvers;
// io/mmg_tables.hpp, io/stopping_tables.hpp). The physical checks are the library's
// (shipman/model/validate.hpp, shipman/prediction/validate.hpp), run on what was read and
// placed at the line of their key. Every problem of the file is reported at once.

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

#include "io/ship_reader.hpp"
#include "io/stopping_tables.hpp"
#include "io/mmg_tables.hpp"
#include "io/toml_path.hpp"
#include "io/toml_reader.hpp"
#include "io/toml_text.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/names.hpp"
#include "shipman/model/validate.hpp"
#include "shipman/prediction/validate.hpp"

namespace shipman {
namespace {

using ship_reader::Reader;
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
  const std::vector<std::string> types(kHullTypes.begin(), kHullTypes.end());
  make_hull_data(s.choice("type", false, types).value_or(types.front()), ship.model);
  std::visit([&](auto& data) { ship_reader::read_model_keys(r, s, data); }, ship.model);
  if (const auto initial = s.choice("initial_condition", false, names_of<InitialCondition>()))
    ship.initial_condition = *parse_name<InitialCondition>(*initial);
  s.finish();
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
  if (const AbkowitzData* a = ship.model_as<AbkowitzData>(); a && !a->propulsion) {
    // w, t and rho serve the X fit only; they are checked all the same.
    ShipData probe;
    AbkowitzData& fit = probe.model.emplace<AbkowitzData>();
    fit.propulsion = PropulsionData{};
    fit.propulsion->wake_fraction = r.wake.value_or(0);
    fit.propulsion->thrust_deduction = r.thrust_deduction.value_or(0);
    fit.propulsion->water_density = r.rho.value_or(1);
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

namespace ship_reader {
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

}  // namespace ship_reader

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
  std::visit([&](auto& data) { ship_reader::read_model_propeller(r, data); }, r.out.ship.model);
  read_approach(r);
  read_steering(r);
  std::visit([&](auto& data) { ship_reader::read_model_tables(r, data); }, r.out.ship.model);
  ship_reader::read_maneuvers(r);
  r.out.ship.stopping = read_stopping_tables(
      r.d, r.top, r.root,
      {&r.out.ship, std::visit([&](const auto& data) { return ship_reader::stop_from_hull(r, data); }, r.out.ship.model)});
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
