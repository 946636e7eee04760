// The ship file's [stopping], [stopping.propeller] and [stopping.engine] tables
// (docs/ship-file.md section 7) read through the loader: the bundled ships' values, the
// sourced defaults, and every refusal at FILE:LINE: KEY with what was expected and what
// was found. The base texts are data/ships/kvlcc2-model.toml (an MMG ship, revolutions
// commanded) and data/ships/mariner.toml (Abkowitz, steam turbine), edited a line at a time.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "shipman/io/propeller_library.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/stopping/crash_stop.hpp"

using namespace shipman;

namespace {

std::string text_of(const char* name) {
  std::ifstream in(std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
const std::string kKvlcc2 = text_of("kvlcc2-model.toml");
const std::string kMariner = text_of("mariner.toml");

std::size_t line_start(const std::string& text, const std::string& what) {
  if (text.compare(0, what.size(), what) == 0) return 0;
  const auto at = text.find("\n" + what);
  if (at == std::string::npos) throw std::runtime_error("no line starts with: " + what);
  return at + 1;
}

/// `text` with the line that starts with `from` replaced by `to` (one or more lines, or "").
std::string with_line(std::string text, const std::string& from, const std::string& to) {
  const auto at = line_start(text, from);
  const auto end = text.find('\n', at);
  return text.replace(at, end - at, to);
}

/// `text` with `lines` added after the line that starts with `after`.
std::string after_line(std::string text, const std::string& after, const std::string& lines) {
  const auto at = line_start(text, after);
  const auto end = text.find('\n', at);
  return text.insert(end + 1, lines + "\n");
}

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

/// The MARINER with its [stopping.engine] replaced by `engine` (the header's lines after it).
std::string mariner_engine(const std::string& engine) {
  std::string t = kMariner;
  const auto at = line_start(t, "[stopping.engine]");
  return t.substr(0, at) + "[stopping.engine]\n" + engine + "\n";
}

const std::string kDiesel =
    "type = \"diesel\"\nfuel_off_time = \"5 s\"\nbrake_torque = 0.25\nrestart_delay = \"5 s\"\n"
    "start_torque = 0.3\ntorque_limit = 0.8\nshaft_inertia = \"80000 kg*m2\"";

}  // namespace

TEST(StoppingLoader, Kvlcc2ModelReadsItsStoppingTables) {
  const ShipFile f = parse_ship_file(kKvlcc2, "kvlcc2-model.toml");
  ASSERT_TRUE(f.ship.stopping.has_value());
  const StoppingData& s = *f.ship.stopping;
  EXPECT_EQ(s.propeller.series, "B4-70");
  EXPECT_DOUBLE_EQ(s.propeller.pitch_ratio, 0.721);
  EXPECT_DOUBLE_EQ(s.propeller.diameter, 0.216);      // [mmg.propeller] D_P
  EXPECT_DOUBLE_EQ(s.propeller.wake_fraction, 0.40);  // w_P0
  EXPECT_DOUBLE_EQ(s.propeller.thrust_deduction, 0.220);
  EXPECT_EQ(s.engine.kind, EngineKind::Revolutions);
  EXPECT_DOUBLE_EQ(s.engine.revolutions.astern_revolutions, 0.65);
  EXPECT_DOUBLE_EQ(s.engine.revolutions.reversal_time, 24.4);
  EXPECT_DOUBLE_EQ(s.engine.revolutions.time_constant, 0);  // no lag unless given
  EXPECT_DOUBLE_EQ(s.hull.draft, 0.46);
  EXPECT_DOUBLE_EQ(s.hull.cross_flow_drag, hoerner_cross_flow_drag(1.27 / (2 * 0.46)));
  EXPECT_DOUBLE_EQ(s.hull.propeller_side_force, 0.04);  // van Berlekom & Goddard
  EXPECT_DOUBLE_EQ(s.hull.blend_low, 0.2);
  EXPECT_DOUBLE_EQ(s.hull.blend_high, 0.4);
  EXPECT_FALSE(s.large_ship_allowance);
  EXPECT_DOUBLE_EQ(s.time_limit, 3600);
  // B4-70 at 0.721 lies between the tabulated 0.6 and 0.8: each coefficient between theirs.
  const auto* b470 = bundled_four_quadrant_library().find("B4-70");
  ASSERT_NE(b470, nullptr);
  const auto lo = at_pitch_ratio(*b470, 0.6), hi = at_pitch_ratio(*b470, 0.8);
  ASSERT_TRUE(lo && hi);
  const double a0 = s.propeller.coefficients.ct_a[0];
  EXPECT_GT(a0, std::min(lo->ct_a[0], hi->ct_a[0]));
  EXPECT_LT(a0, std::max(lo->ct_a[0], hi->ct_a[0]));
}

TEST(StoppingLoader, Kvlcc2StopsInShipLengthsOfAVlcc) {
  // The MMG model stops too, and model and ship (Froude-scaled times) agree in ship lengths.
  double reach[2] = {0, 0};
  const char* names[2] = {"kvlcc2-model.toml", "kvlcc2.toml"};
  for (int i = 0; i < 2; ++i) {
    const ShipFile f = parse_ship_file(text_of(names[i]), names[i]);
    const HullModel hull = hull_model(f.ship);
    State initial;
    initial.u = hull.approach_speed();
    const StoppingModel model(hull, *f.ship.stopping);
    const CrashStopRun run = run_crash_stop(model, initial, 0, f.ship.steering, {});
    ASSERT_TRUE(run.measures.stopped) << names[i] << ": " << run.result.message;
    reach[i] = run.measures.track_reach / hull.length();
    EXPECT_GT(reach[i], 5) << names[i];   // a VLCC: 10-15 L (docs/stopping.md section 5)
    EXPECT_LT(reach[i], 20) << names[i];
    ASSERT_TRUE(run.measures.shaft_reversal_time.has_value());
  }
  EXPECT_NEAR(reach[0], reach[1], 0.02 * reach[1]);
}

TEST(StoppingLoader, TurbineDefaultsAreTheSourcedOnes) {
  // astern_power omitted: 0.40 (Cockcroft & Lameijer, geared steam turbines "about 40%").
  const ShipFile f = parse_ship_file(with_line(kMariner, "astern_power", ""), "mariner.toml");
  EXPECT_DOUBLE_EQ(f.ship.stopping->engine.turbine.astern_power, 0.40);
  const ShipFile d = parse_ship_file(mariner_engine(kDiesel), "mariner.toml");
  EXPECT_EQ(d.ship.stopping->engine.kind, EngineKind::Diesel);
  EXPECT_DOUBLE_EQ(d.ship.stopping->engine.diesel.astern_power, 0.80);       // "usually over 80%"
  EXPECT_DOUBLE_EQ(d.ship.stopping->engine.diesel.brake_revolutions, 0.30);  // air brake below 20-40 %
}

TEST(StoppingLoader, EveryRequiredEngineKeyMissingIsNamed) {
  const int engine = line_of(kMariner, "[stopping.engine]");
  for (const char* key : {"torque_limit", "reversal_time", "shaft_inertia"})
    expect_error(with_line(kMariner, key, ""), engine, std::string("stopping.engine.") + key, "missing; expected");
  const std::string diesel = mariner_engine(kDiesel);
  for (const char* key : {"fuel_off_time", "brake_torque", "restart_delay", "start_torque", "torque_limit",
                          "shaft_inertia"})
    expect_error(with_line(diesel, key, ""), engine, std::string("stopping.engine.") + key, "missing; expected");
  const int k_engine = line_of(kKvlcc2, "[stopping.engine]");
  for (const char* key : {"astern_revolutions", "reversal_time"})
    expect_error(with_line(kKvlcc2, key, ""), k_engine, std::string("stopping.engine.") + key, "missing; expected");
  // An MMG ship has no [power_plant] law to imply the engine: its type is required.
  expect_error(with_line(kKvlcc2, "type = \"revolutions\"", ""), k_engine, "stopping.engine.type", "missing");
}

TEST(StoppingLoader, MissingPropellerTablesAndKeysAreNamed) {
  const int stopping = line_of(kKvlcc2, "[stopping]");
  expect_error(with_line(with_line(with_line(kKvlcc2, "[stopping.propeller]", ""), "series", ""), "pitch_ratio", ""),
               stopping, "stopping.propeller", "missing section [stopping.propeller]");
  const int propeller = line_of(kKvlcc2, "[stopping.propeller]");
  expect_error(with_line(kKvlcc2, "series", ""), propeller, "stopping.propeller.series", "missing; name a bundled");
  // The MMG ship has no [propeller] pitch_ratio to fall back on.
  expect_error(with_line(kKvlcc2, "pitch_ratio", ""), propeller, "stopping.propeller.pitch_ratio", "missing");
}

TEST(StoppingLoader, UnknownSeriesListsTheBundledOnes) {
  const std::string t = with_line(kKvlcc2, "series", "series = \"B4-75\"");
  expect_error(t, line_of(t, "series"), "stopping.propeller.series", "unknown series; expected one of the bundled ones, B3-65, B4-40");
  const std::string e = error_of(t);
  EXPECT_NE(e.find("found \"B4-75\""), std::string::npos) << e;
  EXPECT_EQ(e.find("pitch_ratio"), std::string::npos) << "only the series is at fault:\n" << e;
  for (const auto& s : bundled_four_quadrant_library().series) EXPECT_NE(e.find(s.name), std::string::npos) << s.name;
}

TEST(StoppingLoader, PitchRatioOutsideTheSeriesIsRefusedNotExtrapolated) {
  const std::string high = with_line(kKvlcc2, "pitch_ratio", "pitch_ratio = 1.45");
  expect_error(high, line_of(high, "pitch_ratio"), "stopping.propeller.pitch_ratio",
               "expected P/D within the B4-70 series' tabulated pitch ratios (0.5, 0.6, 0.8, 1, 1.2, 1.4), found 1.45: it is not "
               "extrapolated");
  // A single-pitch series is read only at its P/D 1.0.
  const std::string single = with_line(kKvlcc2, "series", "series = \"B4-55\"");
  expect_error(single, line_of(single, "pitch_ratio"), "stopping.propeller.pitch_ratio", "not extrapolated");
  // From [propeller] pitch_ratio (the MARINER's 0.96) with a screw tabulated only at 1.0.
  const std::string mariner = with_line(kMariner, "series = \"B4-70\"", "series = \"B3-65\"");
  expect_error(mariner, line_of(mariner, "[stopping.propeller]"), "propeller.pitch_ratio",
               "expected P/D within the B3-65 series' tabulated pitch ratios (1), found 0.96");
}

TEST(StoppingLoader, OwnCoefficients) {
  const std::string own = "ct_a = [0.1, 0.2]\nct_b = [0.3, 0.4]\ncq_a = [0.01, 0.02]\ncq_b = [0.03, 0.04]";
  const std::string ok = with_line(with_line(kKvlcc2, "series", own), "pitch_ratio", "");
  const ShipFile f = parse_ship_file(ok, "own.toml");
  EXPECT_EQ(f.ship.stopping->propeller.series, "");
  EXPECT_EQ(f.ship.stopping->propeller.coefficients.cq_b, (std::vector<double>{0.03, 0.04}));
  const std::string unequal = with_line(ok, "cq_a", "cq_a = [0.01]");
  expect_error(unequal, line_of(unequal, "ct_a"), "stopping.propeller.ct_a",
               "expected ct_a, ct_b, cq_a and cq_b of one length (A_0..A_N, B_0..B_N); found 2, 2, 1, 2");
  const std::string missing = with_line(ok, "cq_b", "");
  expect_error(missing, line_of(missing, "[stopping.propeller]"), "stopping.propeller.cq_b", "missing");
  const std::string empty = with_line(ok, "ct_a", "ct_a = []");
  expect_error(empty, line_of(empty, "ct_a"), "stopping.propeller.ct_a", "expected at least one coefficient");
  const std::string both = with_line(kKvlcc2, "pitch_ratio", own);
  expect_error(both, line_of(both, "ct_a"), "stopping.propeller.ct_a",
               "expected a bundled series or the coefficients ct_a, ct_b, cq_a, cq_b, found both (series at line");
}

TEST(StoppingLoader, ThrustPolynomialFormNeedsAThrustPolynomial) {
  const std::string t = with_line(kKvlcc2, "series", "form = \"thrust_polynomial\"");
  expect_error(t, line_of(t, "form"), "stopping.propeller.form", "needs [propulsion] form = \"thrust_polynomial\"");
  const std::string bad = with_line(kKvlcc2, "series", "form = \"kt_kq\"");
  expect_error(bad, line_of(bad, "form"), "stopping.propeller.form", "found \"kt_kq\"");
}

// Found by fuzz_ship_file (CI, stop 20): [stopping] is read before the EHP table is
// validated, so a table with more speeds than powers was read past its end. The loader
// must end in the validator's message, not out of bounds (the ASan build shows it).
TEST(StoppingLoader, EhpTableOfUnequalLengthsIsRefusedNotOverread) {
  const std::string shorter = with_line(kMariner, "effective_power", "effective_power = [286, 414]");
  expect_error(shorter, line_of(shorter, "effective_power"), "resistance.effective_power",
               "expected as many values as resistance.speed (9), found 2");
  const std::string zero = with_line(kMariner, "speed =           [", "speed = [0.0, 8.0, 9.0, 10.0, 11.0, 12.0, 13.0, 14.0, 15.0]");
  const std::string e = error_of(zero);
  EXPECT_NE(e.find("resistance.speed"), std::string::npos) << e;
  EXPECT_NE(e.find("must be positive, found 0"), std::string::npos) << e;
}

TEST(StoppingLoader, OutOfRangeValuesShowWhatWasExpectedAndFound) {
  struct Case {
    const char* locate;    // how the line to report starts
    const char* line;      // the line replaced
    const char* replacement;
    const char* key;
    const char* message;
  };
  const std::string k = kKvlcc2, m = kMariner;
  const std::vector<std::pair<const std::string*, Case>> cases = {
      {&k, {"astern_revolutions", "astern_revolutions", "astern_revolutions = 0", "stopping.engine.astern_revolutions",
            "expected astern revolutions / n0 in (0, 2], found 0"}},
      {&k, {"reversal_time", "reversal_time", "reversal_time = \"-3 s\"", "stopping.engine.reversal_time",
            "expected a time from 0 to 3600 s, found -3 s"}},
      {&k, {"rudder = \"40", "rudder = ", "rudder = \"40 deg\"", "stopping.rudder", "expected at most steering.max_angle = 35 deg, found 40 deg"}},
      {&k, {"time_limit = \"0", "rudder = ", "rudder = \"0 deg\"\ntime_limit = \"0 s\"", "stopping.time_limit",
            "expected a positive time, found 0 s"}},
      {&k, {"cross_flow_drag", "rudder = ", "rudder = \"0 deg\"\ncross_flow_drag = 4", "stopping.cross_flow_drag",
            "expected C_D in (0, 3], found 4"}},
      {&k, {"blend_speeds", "rudder = ", "rudder = \"0 deg\"\nblend_speeds = [0.4, 0.2]", "stopping.blend_speeds",
            "expected [LOW, HIGH], fractions of the approach speed with 0 <= LOW < HIGH <= 1, found [0.4, 0.2]"}},
      {&k, {"propeller_side_force", "rudder = ", "rudder = \"0 deg\"\npropeller_side_force = 0.5", "stopping.propeller_side_force",
            "expected a fraction of the astern thrust within +-0.3, found 0.5"}},
      {&k, {"draft = \"-1", "rudder = ", "rudder = \"0 deg\"\ndraft = \"-1 m\"", "stopping.draft", "expected a positive draft"}},
      {&m, {"astern_power", "astern_power", "astern_power = 2.5", "stopping.engine.astern_power",
            "expected astern power / rated power in (0, 2], found 2.5"}},
      {&m, {"torque_limit", "torque_limit", "torque_limit = 0", "stopping.engine.torque_limit",
            "expected astern torque limit / rated torque in (0, 5], found 0"}},
      {&m, {"shaft_inertia", "shaft_inertia", "shaft_inertia = \"-5 kg*m2\"", "stopping.engine.shaft_inertia",
            "expected a positive moment of inertia, found -5 kg*m2"}},
      {&m, {"shaft_inertia", "shaft_inertia", "shaft_inertia = 80000", "stopping.engine.shaft_inertia", "UNIT one of"}},
      {&m, {"type = \"gas", "type = \"turbine\"", "type = \"gas_turbine\"", "stopping.engine.type", "found \"gas_turbine\""}},
  };
  for (const auto& [base, c] : cases) {
    const std::string t = with_line(*base, c.line, c.replacement);
    SCOPED_TRACE(c.replacement);
    expect_error(t, line_of(t, c.locate), c.key, c.message);
  }
}

TEST(StoppingLoader, UnknownKeysAreRefusedWithASuggestion) {
  const std::string t = after_line(kKvlcc2, "reversal_time", "astern_revolution = 0.7");
  expect_error(t, line_of(t, "astern_revolution ="), "stopping.engine.astern_revolution", "unknown key");
  const std::string u = after_line(kKvlcc2, "rudder = ", "large_ship_allowence = true");
  expect_error(u, line_of(u, "large_ship_allowence"), "stopping.large_ship_allowence", "unknown key");
}
