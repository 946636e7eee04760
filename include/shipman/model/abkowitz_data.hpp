#pragma once
/// The Abkowitz model's data as a ship file gives it (docs/model.md, docs/ship-file.md
/// sections 3-5, docs/propulsion-forms.md): the coefficients, how they are made
/// non-dimensional and hold the rigid body, the propulsion for the X fit, and the
/// rudder-inflow and propulsion forms beyond 1965. Plain data, one alternative of HullData.

#include <optional>
#include <string_view>

#include "shipman/core/enum_names.hpp"
#include "shipman/model/coefficients.hpp"
#include "shipman/model/slipstream.hpp"
#include "shipman/propulsion/propulsion_data.hpp"
#include "shipman/propulsion/thrust_polynomial.hpp"

namespace shipman {

/// Which speed the model is made non-dimensional by (docs/model.md section 2).
enum class SpeedScaling {
  ForwardSpeed,  ///< u, as in 1965: v' = v/u, du' = (u-u0)/u
  TotalSpeed,    ///< U = sqrt(u^2+v^2), as in later PMM sets: v' = v/U, du' = (u-u0)/U
};
/// The names of SpeedScaling in files, on the command line and in results.json (name_of, parse_name).
template <>
struct EnumNames<SpeedScaling> {
  static constexpr std::array<EnumName<SpeedScaling>, 2> table{
      {{SpeedScaling::ForwardSpeed, "forward_speed"}, {SpeedScaling::TotalSpeed, "total_speed"}}};
};

/// Whether the coefficients hold the rigid body's parts (docs/model.md section 3.3).
enum class RigidBodyTerms {
  Included,  ///< as the 1965 tables: XUDOT = m' - X'udot, YR = Yr - m', XVR = Xvr + m', ...
  Separate,  ///< hydrodynamic derivatives only; the rigid body is given by m', x'G, I'z
};
/// The names of RigidBodyTerms in files, on the command line and in results.json (name_of, parse_name).
template <>
struct EnumNames<RigidBodyTerms> {
  static constexpr std::array<EnumName<RigidBodyTerms>, 2> table{
      {{RigidBodyTerms::Included, "included"}, {RigidBodyTerms::Separate, "separate"}}};
};

/// The rigid body in the prime system (docs/model.md section 2), and how the coefficients
/// hold it. With Separate, mass, xg and iz are required; with Included, mass and xg are
/// optional and, given, make the centripetal terms exact in the total-speed scaling.
struct RigidBody {
  RigidBodyTerms terms = RigidBodyTerms::Included;
  std::optional<double> mass;  ///< m' = m / (rho/2 L^3)
  std::optional<double> xg;    ///< x'G = xG / L, positive forward of the origin
  std::optional<double> iz;    ///< I'z = Iz / (rho/2 L^5)
};

/// `[rudder] inflow = "slipstream"` (docs/ship-file.md, docs/propulsion-forms.md section 2):
/// every term whose monomial has delta is a rudder term, taken at the effective angle e
/// and scaled by (c/V)^2, c the inflow speed of the propeller race.
struct SlipstreamForm {
  SlipstreamRudder rudder;
  /// KT of the race's thrust KT rho n^2 D^4 (the source's estimate); unset: the thrust
  /// polynomial's net thrust / (N_p (1 - t)).
  std::optional<double> thrust_coefficient;
  /// The hull's YV, YR, NV, NR hold the rudder at the approach inflow c0 (Abkowitz 1980).
  bool hull_holds_approach_rudder = true;
  /// Y0 and N0 scale with (uA / 2V)^2, the propeller race's induced velocity (the source's form).
  bool induced_velocity_asymmetry = false;
};

/// The rudder-inflow and propulsion forms beyond the 1965 model (issue 12, item 3).
struct ModelForms {
  /// `[propulsion] form = "thrust_polynomial"`: X gets (T(u, n) - R(u)) / (rho/2 L^2 V^2).
  std::optional<ThrustPolynomialPropulsion> thrust_polynomial;
  RevolutionsLaw revolutions_law;  ///< with the thrust polynomial
  std::optional<SlipstreamForm> slipstream;
  bool any() const { return thrust_polynomial || slipstream; }
};

/// `[model] type = "abkowitz"` (the default): the 1965 model and its extensions.
struct AbkowitzData {
  static constexpr std::string_view kType = "abkowitz";  ///< its `[model] type`
  /// Its propeller is the ship file's [propeller] and particulars (not tables of its own).
  static constexpr bool kOwnPropeller = false;
  Coefficients coefficients;                 ///< non-dimensional
  std::optional<PropulsionData> propulsion;  ///< present: XU, XUU, XUUU, X0 are fitted
  SpeedScaling scaling = SpeedScaling::ForwardSpeed;
  RigidBody rigid_body;                      ///< `[model] rigid_body`, mass_prime, xg_prime, iz_prime
  ModelForms forms;                          ///< `[rudder]` and `[propulsion]` beyond the 1965 forms
};

}  // namespace shipman
