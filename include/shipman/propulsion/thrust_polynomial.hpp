#pragma once
/// Propulsion as a thrust polynomial in the ship speed u and the propeller revolutions n,
/// with a resistance law, and the revolutions as an input of the maneuver (docs/propulsion-forms.md
/// sections 1.1 and 1.2, docs/model.md section 6.6). The crash stop's continuation of the
/// polynomial to n < 0 and u < 0 (docs/stopping.md section 2) is StoppingModel's.
///
/// The form of Abkowitz (1980), "Measurement of hydrodynamic characteristics from ship
/// maneuvering trials by system identification", Trans. SNAME 88, 283-318, for the Esso
/// Osaka:
///
///     T(u, n) = rho/2 (a L^2 u^2 + b L^3 u n + c L^4 n^2)        net thrust [N], n [rev/s]
///     R(u)    = rho/2 S CR u^2                                     resistance [N]
///     X'      = (T - R) / (rho/2 L^2 V^2)                          the X equation's share
///
/// and, so that other sources fit, a net thrust from a polynomial in the advance ratio J
/// (the MMG form, Yasukawa and Yoshimura 2015, J. Mar. Sci. Technol. 20, 37-52),
///
///     T(u, n) = N_p (1 - t) rho n^2 D^4 KT(J),   KT(J) = k0 + k1 J + k2 J^2 + ...,   J = (1 - w) u / (n D),
///
/// a resistance coefficient that may vary with the Froude number Fn = |u| / sqrt(g L),
///
///     R(u) = rho/2 A CR(Fn) u |u|,   CR(Fn) = c0 + c1 Fn + c2 Fn^2 + ...   (A: any reference area),
///
/// and a torque form of either kind, which the revolutions laws that follow the engine need:
///
///     Q(u, n) = rho/2 (qa L^3 u^2 + qb L^4 u n + qc L^5 n^2)   or   Q = rho n^2 D^5 KQ(J).
///
/// The quadratic form in u and n and the KT(J) polynomial of degree 2 are the same family
/// (k0 = c L^4 / (2 N_p (1 - t) D^4) ...); degree 3 and more in J is not, and needs n > 0.
/// Every function here is pure; SI throughout (n in rev/s).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "shipman/core/enum_names.hpp"
#include "shipman/core/errors.hpp"

namespace shipman {

/// How a thrust or torque polynomial is written.
enum class PropellerPolynomialKind {
  /// Quadratic in u and n: coefficients {a, b, c} of u^2, u n, n^2; thrust
  /// rho/2 (a L^2 u^2 + b L^3 u n + c L^4 n^2), torque rho/2 (a L^3 u^2 + b L^4 u n + c L^5 n^2).
  SpeedRevolutions,
  /// Polynomial in the advance ratio J = (1 - w) u / (n D): coefficients {k0, k1, ...};
  /// net thrust N_p (1 - t) rho n^2 D^4 KT(J), torque of one propeller rho n^2 D^5 KQ(J).
  AdvanceRatio,
};

/// One thrust or torque polynomial (non-dimensional coefficients).
struct PropellerPolynomial {
  PropellerPolynomialKind kind = PropellerPolynomialKind::SpeedRevolutions;
  std::vector<double> coefficients;  ///< SpeedRevolutions: exactly 3; AdvanceRatio: at least 1
};

/// R(u) = rho/2 A CR(Fn) u |u| with CR(Fn) = sum_i coefficients[i] Fn^i, Fn = |u| / sqrt(g L).
/// One coefficient: a constant CR (the Esso Osaka: CR = 0.00226 on the wetted surface).
struct ResistanceLaw {
  double area = 0;                   ///< reference area A [m^2] (wetted surface S; L^2; L T ...)
  std::vector<double> coefficients;  ///< CR(Fn) coefficients, at least 1
};

/// Everything the thrust-polynomial propulsion needs.
struct ThrustPolynomialPropulsion {
  double length = 0;         ///< L [m], the length of the polynomials' prime system
  double water_density = 0;  ///< rho [kg/m^3]
  PropellerPolynomial thrust;                 ///< net thrust of all propellers
  ResistanceLaw resistance;
  std::optional<PropellerPolynomial> torque;  ///< of one propeller; needed by TorqueExponent and ConstantPower
  /// Revolutions on the approach course [rev/s]; unset: the straight-course equilibrium
  /// T(u0, n0) = R(u0) (equilibrium_revolutions).
  std::optional<double> approach_revolutions;
  // The propeller, read only by the AdvanceRatio forms:
  double diameter = 0;          ///< D [m]
  double wake_fraction = 0;     ///< w, in [0, 1)
  double thrust_deduction = 0;  ///< t, in [0, 1)
  int propellers = 1;           ///< N_p identical propellers (the thrust is of all of them)
};

/// How the revolutions follow the speed during a maneuver.
enum class RevolutionsLawKind {
  Constant,        ///< n = n0
  TorqueExponent,  ///< Q(u, n) / Q0 = (n / n0)^TYPE (the 1965 report's power-plant law)
  ConstantPower,   ///< Q n = Q0 n0 (TYPE = -1)
};
/// The names of RevolutionsLawKind: the ship file's propulsion.revolutions_law (name_of, parse_name).
template <>
struct EnumNames<RevolutionsLawKind> {
  static constexpr std::array<EnumName<RevolutionsLawKind>, 3> table{
      {{RevolutionsLawKind::Constant, "constant"},
       {RevolutionsLawKind::TorqueExponent, "torque_exponent"},
       {RevolutionsLawKind::ConstantPower, "constant_power"}}};
};

struct RevolutionsLaw {
  RevolutionsLawKind kind = RevolutionsLawKind::Constant;
  double torque_exponent = 0;  ///< TYPE, read by TorqueExponent only
};

/// Standard gravity [m/s^2] for the Froude number of ResistanceLaw (CGPM 1901).
inline constexpr double kStandardGravity = 9.80665;

/// Wetted surface by Denny-Mumford, S = L (1.7 T + B Cb) [m^2] (the formula the Esso
/// Osaka's MSS transcription uses for S): L, draft T, beam B [m], block coefficient Cb.
double denny_mumford_wetted_surface(double length, double draft, double beam, double block_coefficient);

/// Net thrust T(u, n) [N] of all propellers. The AdvanceRatio form needs n > 0 (returns 0 at n <= 0).
double net_thrust(const ThrustPolynomialPropulsion& p, double u, double n);
/// Resistance R(u) [N], positive for u > 0 (opposing the motion: u |u|).
double resistance(const ThrustPolynomialPropulsion& p, double u);
/// Torque Q(u, n) [N m] of one propeller; needs p.torque (0 without it). AdvanceRatio: n > 0.
double propeller_torque(const ThrustPolynomialPropulsion& p, double u, double n);
/// The X equation's share (T(u, n) - R(u)) / (rho/2 L^2 V^2), V the reference speed of
/// the prime system (u or U, docs/model.md section 2), V > 0.
double thrust_polynomial_x_prime(const ThrustPolynomialPropulsion& p, double u, double n, double V);

/// Revolutions [rev/s], or why there are none (then n = 0 and `problem` says why).
struct RevolutionsResult {
  double n = 0;
  std::string problem;  ///< "" when n was found
  bool ok() const { return problem.empty(); }
};

/// The straight-course equilibrium n0: T(u0, n0) = R(u0), the lowest such n in
/// [kMinRevolutions, kMaxRevolutions] (a log-spaced scan for the first crossing from
/// T < R to T >= R, then refined to 1e-14 relative). A problem when there is none.
RevolutionsResult equilibrium_revolutions(const ThrustPolynomialPropulsion& p, double approach_speed);
inline constexpr double kMinRevolutions = 1e-4;  ///< [rev/s]
inline constexpr double kMaxRevolutions = 1e4;   ///< [rev/s]

/// n0: p.approach_revolutions when given, else equilibrium_revolutions.
RevolutionsResult approach_revolutions(const ThrustPolynomialPropulsion& p, double approach_speed);

/// The revolutions at ship speed u under `law`, from the approach state (u0, n0):
/// Constant: n0. TorqueExponent: the n > 0 with Q(u, n) / Q(u0, n0) = (n / n0)^TYPE;
/// ConstantPower the same with TYPE = -1. Solved from `guess` (n0 when <= 0: pass the
/// previous n for speed) by Newton's method while its steps stay within a factor 2 and
/// converge to 1e-13 relative (2 or 3 steps from the previous n); failing that, by
/// widening a bracket geometrically on both sides until the residual changes sign (so
/// the root nearest the guess, on a log scale), then by bisection with secant steps
/// (Illinois) to 1e-14 relative. A problem, never NaN, when
/// the torque form is missing, Q0 <= 0, or no n in [kMinRevolutions, kMaxRevolutions]
/// satisfies the law. For TYPE <= 0 and a torque that grows with n the root is unique.
RevolutionsResult revolutions_at_speed(const ThrustPolynomialPropulsion& p, const RevolutionsLaw& law, double u,
                                       double approach_speed, double n0, double guess = 0);

/// Every problem of `p` with `law` at the approach speed u0, keyed as in the ship file
/// (docs/propulsion-forms.md): "particulars.length_between_perpendiculars",
/// "particulars.water_density", "propulsion.thrust" (or "propulsion.thrust_kt"),
/// "propulsion.resistance_coefficient", "propulsion.resistance_area",
/// "propulsion.torque" (or "propulsion.torque_kq"), "propulsion.revolutions",
/// "propulsion.revolutions_law", "propulsion.torque_exponent", "propeller.diameter",
/// "propeller.wake_fraction", "propeller.thrust_deduction", "propeller.count",
/// "approach.speed". Checks: finite values and the right counts; L, rho, A, u0 > 0;
/// the thrust grows with n (c > 0, k0 > 0); CR(Fn0) > 0; n0 > 0 when given, else an
/// equilibrium n0 that exists; a torque form when the law needs it, Q0 > 0, a finite
/// TYPE, and the law solvable at every speed from 0.2 u0 to 1.2 u0 (a maneuver only
/// slows the ship). Empty: valid. No file or line is set.
std::vector<InputProblem> validate(const ThrustPolynomialPropulsion& p, const RevolutionsLaw& law,
                                   double approach_speed);

/// "" when T(u0, n0) and R(u0) agree to 1 %, else a warning that the approach course is
/// not an equilibrium (the ship will speed up or slow down before any rudder is put
/// over) and which n0 would balance it. For a given n0 only (an equilibrium n0 agrees).
std::string approach_balance_warning(const ThrustPolynomialPropulsion& p, double approach_speed);

}  // namespace shipman
