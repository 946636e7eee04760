// Golden test: the report's page 2 (X coefficients from EHP and open-water data),
// tests/golden/data/xfit.csv. The report does not say how it read the open-water
// curves; shipman uses a least-squares quartic in J^2 (docs/propulsion.md). Tolerances are those of
// issue 2: 0.5 % on every force and X' column, 0.1 rpm, 0.5e-5 on XU, XUU, XUUU. A cell
// whose printed value is zero is compared with an absolute tolerance of 0.01 printed
// units (X at u0 is zero by construction), and so is the faired value at u0, which is the
// fit's constant X0 (printed -0.03): a relative tolerance means nothing there.

#include <gtest/gtest.h>

#include <cmath>

#include "../support/reference.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/propulsion/xfit.hpp"

using namespace shipman;
using namespace shipman::test;

namespace {

XFitResult mariner_fit(Interpolation m = Interpolation::QuarticInJ2) {
  const ShipFile f = load_ship_file(mariner_path());
  return fit_x_coefficients(*f.ship.model_as<AbkowitzData>()->propulsion, f.ship.particulars.length_between_perpendiculars,
                            f.ship.approach_speed, *f.ship.particulars.propeller_diameter, m);
}

void expect_close(double value, double ref, double rel, const std::string& where) {
  EXPECT_NEAR(value, ref, ref == 0 ? 0.01 : rel * std::abs(ref)) << where;
}

constexpr double kFairedAtApproachTolerance = 0.01;  // one printed digit, e-5

}  // namespace

TEST(GoldenXFit, Page2EveryRowWithinTolerance) {
  const XFitResult fit = mariner_fit();
  const auto table = reference_table("xfit.csv");
  ASSERT_EQ(fit.rows.size(), table.size());
  const double lb5 = 1e5 * units::kPoundForce;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const XFitRow& r = fit.rows[i];
    const Row& ref = table[i];
    const std::string where = "xfit.csv (report page 2), row " + ref.at("speed_kn") + " kn";
    EXPECT_NEAR(r.speed / units::kKnot, num(ref, "speed_kn"), 1e-9) << where;
    expect_close(r.resistance / lb5, num(ref, "resistance_1e5_lb"), 0.005, where + ", RESIST.");
    expect_close(r.thrust / lb5, num(ref, "thrust_1e5_lb"), 0.005, where + ", THRUST");
    expect_close(r.torque / (lb5 * units::kFoot), num(ref, "torque_1e5_lbft"), 0.005, where + ", TORQUE");
    EXPECT_NEAR(r.revolutions * 60, num(ref, "revolutions_rpm"), 0.1) << where << ", REVS.";
    expect_close(r.x_force / lb5, num(ref, "x_force_1e5_lb"), 0.005, where + ", X");
    EXPECT_NEAR(r.du, num(ref, "du_prime"), 0.0005) << where << ", DELU";
    expect_close(r.x_prime * 1e5, num(ref, "x_prime_1e5"), 0.005, where + ", X'");
    if (r.du == 0)
      EXPECT_NEAR(r.x_prime_faired * 1e5, num(ref, "x_prime_faired_1e5"), kFairedAtApproachTolerance)
          << where << ", X FAIRED (= X0)";
    else
      expect_close(r.x_prime_faired * 1e5, num(ref, "x_prime_faired_1e5"), 0.005, where + ", X FAIRED");
  }
}

TEST(GoldenXFit, FittedCoefficientsWithinHalfE5) {
  // tests/golden/data/stability.csv: XU = -120.0, XUU = 45.0, XUUU = -10.3 (e-5), page 2 bottom.
  const XFitResult fit = mariner_fit();
  const auto table = reference_table("stability.csv");
  std::map<std::string, double> ref;
  for (const auto& row : table) ref[row.at("quantity")] = num(row, "value");
  EXPECT_NEAR(fit.XU * 1e5, ref.at("XU_fitted_1e5"), 0.5) << "stability.csv XU_fitted_1e5";
  EXPECT_NEAR(fit.XUU * 1e5, ref.at("XUU_fitted_1e5"), 0.5) << "stability.csv XUU_fitted_1e5";
  EXPECT_NEAR(fit.XUUU * 1e5, ref.at("XUUU_fitted_1e5"), 0.5) << "stability.csv XUUU_fitted_1e5";
  // Page 1: revolutions 68.6 rpm, printed to 0.1.
  EXPECT_NEAR(fit.n0 * 60, 68.6, 0.05) << "mariner_ship.csv revolutions_at_approach";
}

TEST(GoldenXFit, InterpolatingSchemesMissTheToleranceAt14Knots) {
  // Documents why the default is a smoothing fit: every interpolating reading of the
  // open-water table misses the page-2 X' at 14 kn by more than 0.5 % (docs/propulsion.md).
  const auto table = reference_table("xfit.csv");
  const double ref14 = num(table[7], "x_prime_1e5");
  for (auto m : {Interpolation::Linear, Interpolation::Lagrange4, Interpolation::NaturalSpline}) {
    const XFitResult fit = mariner_fit(m);
    EXPECT_GT(std::abs(fit.rows[7].x_prime * 1e5 - ref14), 0.005 * ref14) << interpolation_name(m);
  }
}
