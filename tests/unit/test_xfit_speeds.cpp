// Which speeds of the EHP table the X fit uses (docs/model.md section 6.4, issue 11 item 9):
// up to the approach speed and the first row at or above it; rows faster than that, and
// rows without a propeller operating point, are left out with a warning; too few rows,
// or an approach speed outside the table, is an error that says what to do.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../support/reference.hpp"
#include "shipman/core/errors.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/propulsion/xfit.hpp"

using namespace shipman;

namespace {

const ShipData& mariner() {
  static const ShipData ship = load_ship_file(test::mariner_path()).ship;
  return ship;
}

XFitResult fit(const PropulsionData& data, double u0_kn) {
  const ShipData& s = mariner();
  return fit_x_coefficients(data, s.particulars.length_between_perpendiculars, u0_kn * units::kKnot,
                            *s.particulars.propeller_diameter, Interpolation::QuarticInJ2);
}

/// The MARINER's EHP table with rows added up to `top_kn`. The added EHP values follow
/// EHP ~ V^3.2 from the 15 kn row: invented for these tests, which use them only where
/// the fit is shown to leave them out, or to give the 20 kn approach a resistance.
PropulsionData extended_to(double top_kn) {
  PropulsionData data = *mariner().model_as<AbkowitzData>()->propulsion;
  const double v15 = data.speeds.back(), p15 = data.effective_power.back();
  for (double kn = 16; kn <= top_kn + 1e-9; kn += 1) {
    data.speeds.push_back(kn * units::kKnot);
    data.effective_power.push_back(p15 * std::pow(kn * units::kKnot / v15, 3.2));
  }
  return data;
}

std::string message_of(const InputError& e) { return e.problems().at(0).message; }

bool any_warning(const XFitResult& f, const std::string& text) {
  return std::any_of(f.warnings.begin(), f.warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

}  // namespace

TEST(XFitSpeeds, RowsAboveTheApproachSpeedAreLeftOutAndDoNotChangeTheFit) {
  const XFitResult plain = fit(*mariner().model_as<AbkowitzData>()->propulsion, 15);
  const XFitResult extended = fit(extended_to(20), 15);
  ASSERT_EQ(extended.rows.size(), plain.rows.size());  // 7 to 15 kn, as the report
  EXPECT_EQ(extended.X0, plain.X0);
  EXPECT_EQ(extended.XU, plain.XU);
  EXPECT_EQ(extended.XUU, plain.XUU);
  EXPECT_EQ(extended.XUUU, plain.XUUU);
  EXPECT_TRUE(any_warning(extended, "the EHP rows at 16.00 kn, 17.00 kn, 18.00 kn, 19.00 kn, 20.00 kn are left out"));
  EXPECT_TRUE(plain.warnings.empty());
}

TEST(XFitSpeeds, TheFirstRowAboveTheApproachSpeedIsKept) {
  // u0 = 14.5 kn lies between two rows: the 15 kn row keeps it inside the fitted range.
  const XFitResult f = fit(extended_to(20), 14.5);
  ASSERT_FALSE(f.rows.empty());
  EXPECT_NEAR(f.rows.back().speed / units::kKnot, 15.0, 1e-9);
  EXPECT_TRUE(any_warning(f, "the EHP rows at 16.00 kn"));
}

TEST(XFitSpeeds, ApproachSpeedBeyondTheTableSaysWhatToDo) {
  try {
    (void)fit(*mariner().model_as<AbkowitzData>()->propulsion, 20);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = message_of(e);
    EXPECT_NE(m.find("extend the table up to 20.00 kn"), std::string::npos) << m;
    EXPECT_NE(m.find("give X0, XU, XUU and XUUU in [coefficients]"), std::string::npos) << m;
    EXPECT_EQ(e.problems().at(0).key, "resistance.speed");
  }
}

TEST(XFitSpeeds, TwentyKnotsFromAnExtendedTableLeavesOutRowsWithoutAnOperatingPoint) {
  // The case of issue 11: the table extended to 20 kn; at the higher approach revolutions
  // the slow rows need advance ratios below the open-water table.
  const XFitResult f = fit(extended_to(20), 20);
  ASSERT_GE(f.rows.size(), 4u);
  EXPECT_NEAR(f.rows.back().speed / units::kKnot, 20.0, 1e-9);
  const double lowest = f.rows.front().speed / units::kKnot;
  EXPECT_GT(lowest, 7.0);  // some slow rows had no operating point
  EXPECT_TRUE(any_warning(f, "EHP rows left out of the X fit: at 7.00"));
  EXPECT_TRUE(any_warning(f, "no operating point inside the open-water table"));
  // Every row used has its operating point inside the table (no extrapolation allowed).
  for (const XFitRow& r : f.rows) {
    EXPECT_GE(r.advance_ratio, mariner().model_as<AbkowitzData>()->propulsion->open_water.J.front()) << r.speed / units::kKnot << " kn";
    EXPECT_LE(r.advance_ratio, mariner().model_as<AbkowitzData>()->propulsion->open_water.J.back()) << r.speed / units::kKnot << " kn";
  }
  // The fit holds at the approach speed: X' there is the constant term, near 0.
  EXPECT_LT(std::abs(f.X0), 1e-5);
}

TEST(XFitSpeeds, FewerThanFourRowsWithAnOperatingPointIsAnErrorThatSaysWhatToDo) {
  PropulsionData data = *mariner().model_as<AbkowitzData>()->propulsion;
  auto& ow = data.open_water;
  // Keep J >= 0.75 only: at 15 kn J0 = 0.85, and below about 13 kn J falls under 0.75.
  std::size_t first = 0;
  while (ow.J[first] < 0.75 - 1e-12) ++first;
  ow.J.erase(ow.J.begin(), ow.J.begin() + static_cast<long>(first));
  ow.KT.erase(ow.KT.begin(), ow.KT.begin() + static_cast<long>(first));
  ow.KQ.erase(ow.KQ.begin(), ow.KQ.begin() + static_cast<long>(first));
  try {
    (void)fit(data, 15);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string m = message_of(e);
    EXPECT_NE(m.find("the X fit needs at least 4 speeds of the EHP table with a propeller operating point, found 3"),
              std::string::npos) << m;
    EXPECT_NE(m.find("at 7.00, 8.00, 9.00, 10.00, 11.00, 12.00 kn the power-plant law"), std::string::npos) << m;
    EXPECT_NE(m.find("give X0, XU, XUU and XUUU in [coefficients]"), std::string::npos) << m;
  }
}
