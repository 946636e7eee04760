// The ship file's `[model] type = "mmg"` and its [mmg], [mmg.hull], [mmg.propeller] and
// [mmg.rudder] tables (docs/ship-file.md section 6) read through the loader: the bundled
// KVLCC2 L7 model's values in SI, every missing key and refused table at FILE:LINE of the
// key (or its section), each check of validate_mmg(), and `--set` over the MMG keys. The
// base text is data/ships/kvlcc2-model.toml, edited one line at a time.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/io/ship_overrides.hpp"
#include "shipman/model/mmg.hpp"

using namespace shipman;

namespace {

const std::string kKvlcc2 = std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/kvlcc2-model.toml";

std::string kvlcc2_text() {
  std::ifstream in(kKvlcc2);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Where the first line that starts with `what` starts in `text` (comments do not count).
std::size_t line_start(const std::string& text, const std::string& what) {
  if (text.compare(0, what.size(), what) == 0) return 0;
  const auto at = text.find("\n" + what);
  if (at == std::string::npos) throw std::runtime_error("no line starts with: " + what);
  return at + 1;
}

/// `text` with the whole line that starts with `from` replaced by `to` (a line, or "").
std::string with_line(std::string text, const std::string& from, const std::string& to) {
  const auto at = line_start(text, from);
  const auto end = text.find('\n', at);
  return text.replace(at, end - at, to);
}

/// `text` with the table whose header is `header` removed, up to the next header.
std::string without_table(std::string text, const std::string& header) {
  const auto at = line_start(text, header);
  const auto next = text.find("\n[", at + 1);
  return text.erase(at, next == std::string::npos ? std::string::npos : next + 1 - at);
}

/// 1-based number of the first line of `text` that starts with `what`.
int line_of(const std::string& text, const std::string& what) {
  const auto at = line_start(text, what);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

std::string error_of(const std::string& text) {
  try {
    parse_ship_file(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// Expects "bad.toml:LINE: KEY: ...MESSAGE..." ("bad.toml: KEY:" for line 0) in the error of `text`.
void expect_error(const std::string& text, int line, const std::string& key, const std::string& message) {
  const std::string e = error_of(text);
  std::string head = "bad.toml";
  if (line > 0) head.append(":").append(std::to_string(line));
  head.append(": ").append(key).append(": ");
  const auto at = e.find(head);
  EXPECT_NE(at, std::string::npos) << "expected \"" << head << "\" in:\n" << e;
  if (at != std::string::npos) {
    const std::string rest = e.substr(at + head.size(), e.find('\n', at) - at - head.size());
    EXPECT_NE(rest.find(message), std::string::npos) << "expected \"" << message << "\" in: " << rest;
  }
}

const MmgParameters& mmg_of(const ShipFile& f) {
  if (!f.ship.model_as<MmgParameters>()) throw std::runtime_error("not an MMG ship");
  return *f.ship.model_as<MmgParameters>();
}

struct TableKeys {
  const char* header;
  const char* table;
  std::vector<const char*> keys;
};

// Every required key of the four tables, as the loader reads them (f_alpha: see below).
const std::vector<TableKeys> kRequired = {
    {"[mmg]", "mmg", {"draft", "displacement_volume", "x_G", "k_zz", "m_x", "m_y", "J_z"}},
    {"[mmg.hull]",
     "mmg.hull",
     {"R_0", "X_vv", "X_vr", "X_rr", "X_vvvv", "Y_v", "Y_r", "Y_vvv", "Y_vvr", "Y_vrr", "Y_rrr", "N_v", "N_r", "N_vvv",
      "N_vvr", "N_vrr", "N_rrr"}},
    {"[mmg.propeller]", "mmg.propeller", {"D_P", "K_T", "t_P", "w_P0", "x_P", "C_1", "C_2_plus", "C_2_minus"}},
    {"[mmg.rudder]",
     "mmg.rudder",
     {"A_R", "H_R", "x_R", "t_R", "a_H", "x_H", "epsilon", "kappa", "l_R", "gamma_R_plus", "gamma_R_minus"}},
};

}  // namespace

TEST(MmgLoader, Kvlcc2LoadsInSi) {
  const ShipFile f = load_ship_file(kKvlcc2);
  const MmgParameters& m = mmg_of(f);
  EXPECT_DOUBLE_EQ(f.ship.particulars.length_between_perpendiculars, 7.0);
  EXPECT_DOUBLE_EQ(f.ship.approach_speed, 1.179);
  EXPECT_NEAR(f.ship.steering.rate, 15.68 * units::kPi / 180, 1e-15);
  EXPECT_DOUBLE_EQ(m.water_density, 1000);
  EXPECT_DOUBLE_EQ(m.draft, 0.46);
  EXPECT_DOUBLE_EQ(m.displacement_volume, 3.27);
  EXPECT_DOUBLE_EQ(m.xg, 0.25);
  EXPECT_DOUBLE_EQ(m.yaw_gyradius, 1.75);
  EXPECT_DOUBLE_EQ(m.added_mass_x, 0.022);
  EXPECT_DOUBLE_EQ(m.added_mass_y, 0.223);
  EXPECT_DOUBLE_EQ(m.added_inertia, 0.011);
  EXPECT_DOUBLE_EQ(m.hull.R0, 0.022);
  EXPECT_DOUBLE_EQ(m.hull.Y_vvv, -1.607);
  EXPECT_DOUBLE_EQ(m.hull.N_vvr, -0.294);
  EXPECT_DOUBLE_EQ(m.hull.N_rrr, -0.013);
  EXPECT_DOUBLE_EQ(m.propeller.diameter, 0.216);
  EXPECT_EQ(m.propeller.kt, (std::array<double, 3>{0.2931, -0.2753, -0.1385}));
  EXPECT_DOUBLE_EQ(m.propeller.wake_fraction, 0.40);
  EXPECT_DOUBLE_EQ(m.propeller.position, -0.48);
  EXPECT_DOUBLE_EQ(m.propeller.wake_c2_plus, 1.6);
  EXPECT_DOUBLE_EQ(m.propeller.wake_c2_minus, 1.1);
  EXPECT_FALSE(m.propeller.revolutions.has_value());  // n_P not given: the self-propulsion point
  EXPECT_DOUBLE_EQ(m.rudder.area, 0.0539);
  EXPECT_DOUBLE_EQ(m.rudder.height, 0.345);
  EXPECT_DOUBLE_EQ(m.rudder.position, -0.5);
  EXPECT_DOUBLE_EQ(m.rudder.force_position, -0.464);
  EXPECT_DOUBLE_EQ(m.rudder.lift_gradient, 2.747);
  EXPECT_DOUBLE_EQ(m.rudder.lateral_position, -0.710);
  EXPECT_DOUBLE_EQ(m.rudder.straightening_plus, 0.640);
  EXPECT_DOUBLE_EQ(m.rudder.straightening_minus, 0.395);
  // The page-1 propeller diameter is the MMG one.
  EXPECT_DOUBLE_EQ(f.ship.particulars.propeller_diameter.value_or(0), 0.216);
  // The self-propulsion point of these data: 11.85 rev/s (an independent computation of
  // X = 0 at 1.179 m/s with d = 0.46 m, tests/golden/data/README.md, KVLCC2 section).
  const MmgModel model(m, 7.0, 1.179);
  EXPECT_NEAR(model.revolutions(), 11.85, 0.01);
  EXPECT_NEAR(model.self_propulsion().surge_force, 0, 1e-9 * model.self_propulsion().resistance);
}

TEST(MmgLoader, UnitsOfTheDimensionalKeys) {
  const std::string t = kvlcc2_text();
  const ShipFile f =
      parse_ship_file(with_line(with_line(t, "A_R", "A_R = \"0.580 ft2\""), "# n_P", "n_P = \"600 rpm\""), "units.toml");
  EXPECT_NEAR(mmg_of(f).rudder.area, 0.580 * 0.3048 * 0.3048, 1e-15);
  EXPECT_NEAR(*mmg_of(f).propeller.revolutions, 10.0, 1e-12);
  // A number without its unit, and a unit of another dimension, are refused.
  expect_error(with_line(t, "D_P", "D_P = 0.216"), line_of(t, "D_P"), "mmg.propeller.D_P", "(the unit is missing)");
  expect_error(with_line(t, "displacement_volume", "displacement_volume = \"3.27 m2\""), line_of(t, "displacement_volume"),
               "mmg.displacement_volume", "volume");
}

TEST(MmgLoader, EveryMissingKeyIsNamedAtItsTable) {
  const std::string t = kvlcc2_text();
  for (const auto& table : kRequired)
    for (const char* key : table.keys) {
      SCOPED_TRACE(key);
      const std::string text = with_line(t, std::string(key) + " ", "");
      expect_error(text, line_of(text, table.header), std::string(table.table) + "." + key, "missing");
    }
  // The rudder's lift gradient: f_alpha or aspect_ratio, one of them.
  const std::string no_f = with_line(t, "f_alpha", "");
  expect_error(no_f, line_of(no_f, "[mmg.rudder]"), "mmg.rudder.f_alpha", "give the rudder's lift gradient f_alpha or its aspect_ratio");
  // The water density serves every force and the mass: required for the MMG model.
  expect_error(with_line(t, "water_density", ""), 0, "particulars.water_density", "missing; the MMG model needs the water density");
}

TEST(MmgLoader, EveryMissingTableIsNamed) {
  const std::string t = kvlcc2_text();
  for (const char* sub : {"hull", "propeller", "rudder"}) {
    const std::string text = without_table(t, std::string("[mmg.") + sub + "]");
    expect_error(text, line_of(text, "[mmg]"), std::string("mmg.") + sub, "missing section [mmg." + std::string(sub) + "]");
  }
  std::string none = t;
  for (const char* h : {"[mmg.rudder]", "[mmg.propeller]", "[mmg.hull]", "[mmg]"}) none = without_table(none, h);
  expect_error(none, 0, "mmg", "missing section [mmg]");
}

TEST(MmgLoader, AbkowitzTablesAndKeysAreRefused) {
  const std::string t = kvlcc2_text();
  for (const char* table : {"coefficients", "propulsion", "resistance", "open_water", "power_plant", "rudder", "propeller"}) {
    SCOPED_TRACE(table);
    const std::string text = t + "\n[" + table + "]\nx = 1\n";
    expect_error(text, line_of(text, std::string("[") + table + "]"), table,
                 "[" + std::string(table) + "] belongs to the Abkowitz model; with [model] type = \"mmg\"");
  }
  for (const char* key : {"speed_scaling = \"total_speed\"", "coefficient_scale = 1e-5", "rigid_body = \"separate\"",
                          "mass_prime = 0.01", "xg_prime = 0.03", "iz_prime = 0.001"}) {
    SCOPED_TRACE(key);
    const std::string text = with_line(t, "type = \"mmg\"", std::string("type = \"mmg\"\n") + key);
    const std::string name = std::string(key).substr(0, std::string(key).find(' '));
    expect_error(text, line_of(text, name), "model." + name, "only for the Abkowitz model");
  }
  // [model] initial_condition is the one other key both models take.
  const ShipFile f = parse_ship_file(with_line(t, "type = \"mmg\"", "type = \"mmg\"\ninitial_condition = \"neutral_rudder\""), "ok.toml");
  EXPECT_EQ(f.ship.initial_condition, InitialCondition::NeutralRudder);
  // And the [mmg] tables without type = "mmg" (the default is the Abkowitz model).
  const std::string abkowitz = with_line(t, "type = \"mmg\"", "");
  expect_error(abkowitz, line_of(abkowitz, "[mmg]"), "mmg", "the [mmg] tables need [model] type = \"mmg\"");
  expect_error(with_line(t, "type = \"mmg\"", "type = \"mgm\""), line_of(t, "type = "), "model.type", "mmg");
}

TEST(MmgLoader, ValidateMmgChecks) {
  const std::string t = kvlcc2_text();
  struct Case {
    const char* line_start;
    const char* replacement;
    const char* key;
    const char* message;
  };
  for (const Case& c : std::vector<Case>{
           {"R_0", "R_0 = 0.0", "mmg.hull.R_0", "R'_0 must be positive, found 0"},
           {"R_0", "R_0 = -0.022", "mmg.hull.R_0", "R'_0 must be positive, found -0.022"},
           {"w_P0", "w_P0 = 1.0", "mmg.propeller.w_P0", "the wake fraction w_P0 must lie in [0, 1), found 1"},
           {"w_P0", "w_P0 = -0.1", "mmg.propeller.w_P0", "must lie in [0, 1)"},
           {"t_P", "t_P = 1.2", "mmg.propeller.t_P", "the thrust deduction t_P must lie in [0, 1)"},
           {"t_R", "t_R = 1.0", "mmg.rudder.t_R", "must lie in [0, 1)"},
           {"H_R", "H_R = \"0.20 m\"", "mmg.rudder.H_R", "eta = D_P/H_R is the share of the rudder span"},
           {"x_G", "x_G = \"3.5 m\"", "mmg.x_G", "the centre of gravity must lie within the hull (|x_G| < L/2 = 3.5 m)"},
           {"x_G", "x_G = \"-3.6 m\"", "mmg.x_G", "found -3.6 m"},
           {"K_T", "K_T = [0.2931, -0.2753]", "mmg.propeller.K_T", "expected the three coefficients [k0, k1, k2]"},
           {"K_T", "K_T = [-0.01, -0.2753, -0.1385]", "mmg.propeller.K_T", "k0 = K_T(J = 0) must be positive"},
           {"x_P", "x_P = -4.8", "mmg.propeller.x_P", "|x'_P| <= 0.6"},
           {"x_R", "x_R = 0.5", "mmg.rudder.x_R", "aft of midship"},
           {"x_H", "x_H = -4.64", "mmg.rudder.x_H", "|x'_H| <= 0.6"},
           {"C_2_plus", "C_2_plus = 0", "mmg.propeller.C_2_plus", "C_2 must be a positive number"},
           {"C_1", "C_1 = -2", "mmg.propeller.C_1", ">= 0"},
           {"f_alpha", "f_alpha = 0", "mmg.rudder.f_alpha", "lift gradient f_alpha must be positive"},
           {"f_alpha", "f_alpha = 2.747\naspect_ratio = 1.827", "mmg.rudder.aspect_ratio", "give f_alpha or aspect_ratio"},
           {"f_alpha", "aspect_ratio = -1", "mmg.rudder.aspect_ratio", "must be positive, found -1"},
           {"epsilon", "epsilon = 0", "mmg.rudder.epsilon", "must be positive"},
           {"kappa", "kappa = -0.5", "mmg.rudder.kappa", ">= 0"},
           {"gamma_R_minus", "gamma_R_minus = -0.395", "mmg.rudder.gamma_R_minus", ">= 0"},
           {"m_y", "m_y = -0.223", "mmg.m_y", "the added mass m'_y"},
           {"k_zz", "k_zz = \"0 m\"", "mmg.k_zz", "must be positive"},
           {"draft =", "draft = \"-0.46 m\"", "mmg.draft", "must be positive, found \"-0.46 m\""},
           {"# n_P", "n_P = \"0 rev/s\"", "mmg.propeller.n_P", "must be positive"},
           {"N_r ", "Nr = -0.049", "mmg.hull.Nr", "unknown key (did you mean \"N_r\"?)"},
           {"Y_vrr", "Y_vrr = nan", "mmg.hull.Y_vrr", "finite"},
       }) {
    SCOPED_TRACE(c.replacement);
    const std::string text = with_line(t, c.line_start, c.replacement);
    const std::string key_name = c.key + std::string(c.key).rfind('.') + 1;
    expect_error(text, line_of(text, key_name + " "), c.key, c.message);
  }
  // No positive n_P gives X = 0 when K_T rises so steeply with J that (1 - t_P) T - R_0, a
  // quadratic in n_P, stays above 0 (k2 = 10: its discriminant is negative at U0).
  const std::string weak = with_line(t, "K_T", "K_T = [0.01, -0.3, 10.0]");
  expect_error(weak, line_of(weak, "K_T"), "mmg.propeller.K_T", "no positive revolutions n_P give (1 - t_P) T = R_0");
  EXPECT_EQ(error_of(with_line(weak, "# n_P", "n_P = \"10 rev/s\"")), "no error");  // given: not solved
}

TEST(MmgLoader, AspectRatioGivesFujiisLiftGradient) {
  // f_alpha = 6.13 Lambda / (Lambda + 2.25): Lambda = 1.827 is the paper's 2.747.
  const ShipFile f = parse_ship_file(with_line(kvlcc2_text(), "f_alpha", "aspect_ratio = 1.827"), "fujii.toml");
  EXPECT_NEAR(mmg_of(f).rudder.lift_gradient, 6.13 * 1.827 / (1.827 + 2.25), 1e-15);
  EXPECT_NEAR(mmg_of(f).rudder.lift_gradient, 2.747, 5e-4);
  const ShipFile two = parse_ship_file(with_line(kvlcc2_text(), "f_alpha", "aspect_ratio = 2.0"), "fujii.toml");
  EXPECT_NEAR(mmg_of(two).rudder.lift_gradient, 6.13 * 2 / 4.25, 1e-15);
}

TEST(MmgLoader, SetOverridesTheMmgKeys) {
  const ShipFile plain = load_ship_file(kKvlcc2);
  const ShipFile set = load_ship_file(kKvlcc2,
                                      {{"mmg.hull.N_r", "-0.06"},
                                       {"mmg.propeller.x_P", "-0.55"},
                                       {"mmg.propeller.n_P", "12 rev/s"},
                                       {"mmg.rudder.A_R", "\"0.0654 m2\""},
                                       {"mmg.k_zz", "1.68 m"}},
                                      "--set");
  EXPECT_DOUBLE_EQ(mmg_of(set).hull.N_r, -0.06);
  EXPECT_DOUBLE_EQ(mmg_of(plain).hull.N_r, -0.049);
  EXPECT_DOUBLE_EQ(mmg_of(set).hull.N_v, mmg_of(plain).hull.N_v);  // the rest of the table stays
  EXPECT_DOUBLE_EQ(mmg_of(set).propeller.position, -0.55);
  EXPECT_DOUBLE_EQ(*mmg_of(set).propeller.revolutions, 12.0);
  EXPECT_DOUBLE_EQ(mmg_of(set).rudder.area, 0.0654);
  EXPECT_DOUBLE_EQ(mmg_of(set).yaw_gyradius, 1.68);
  EXPECT_EQ(set.key_lines.at("mmg.hull.N_v"), plain.key_lines.at("mmg.hull.N_v"));
  // A value set that fails a check is reported at the option, not at the file's line.
  try {
    (void)load_ship_file(kKvlcc2, {{"mmg.hull.R_0", "-1"}, {"mmg.hull.Nr", "-0.06"}}, "--set");
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    const auto& p = e.problems();
    ASSERT_EQ(p.size(), 2u) << e.what();
    for (const auto& q : p) EXPECT_EQ(q.file, "--set") << e.what();
    EXPECT_NE(std::string(e.what()).find("mmg.hull.R_0: the resistance coefficient R'_0 must be positive"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("mmg.hull.Nr: unknown key (did you mean \"N_r\"?)"), std::string::npos) << e.what();
  }
}
