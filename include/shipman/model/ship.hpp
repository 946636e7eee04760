#pragma once
/// Plain data describing a ship, as read from a ship file (docs/ship-file.md) and
/// converted to SI. No behaviour here: the model, the propulsion fit and the maneuvers
/// take these structs as input.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/core/enum_names.hpp"
#include "shipman/core/units.hpp"
#include "shipman/model/coefficients.hpp"
#include "shipman/model/mmg.hpp"
#include "shipman/model/slipstream.hpp"
#include "shipman/model/stopping_data.hpp"
#include "shipman/propulsion/propulsion_data.hpp"
#include "shipman/propulsion/thrust_polynomial.hpp"

namespace shipman {

/// Principal particulars (the report's page 1). Lengths [m], mass [kg].
struct Particulars {
  double length_between_perpendiculars = 0;  ///< L, used to non-dimensionalise [m]
  std::optional<double> length_waterline;    ///< [m], printed only
  std::optional<double> beam;                ///< moulded beam [m], printed only
  std::optional<double> draft_forward;       ///< [m], printed only
  std::optional<double> draft_aft;           ///< [m], printed only
  std::optional<double> lcg;                 ///< from the origin, positive forward [m], printed only
  std::optional<double> radius_of_gyration;  ///< [m], printed only
  std::optional<double> displacement;        ///< [kg], printed only
  int propeller_count = 1;
  std::optional<double> propeller_diameter;  ///< D [m]; required for the X fit
  std::optional<double> pitch_ratio;         ///< P/D at 0.7 R, printed only
  std::optional<double> area_ratio;          ///< projected / disc area, printed only
};

/// How the steering gear follows an order.
enum class SteeringModel {
  ConstantRate,  ///< 1965: constant rate after the time lag, then held (docs/model.md section 8.1)
  Servo,         ///< first-order servo, rate-limited: delta' = clamp((delta_c - delta)/T, +-rate)
};
/// The names of SteeringModel in files, on the command line and in results.json (name_of, parse_name).
template <>
struct EnumNames<SteeringModel> {
  static constexpr std::array<EnumName<SteeringModel>, 2> table{
      {{SteeringModel::ConstantRate, "constant_rate"}, {SteeringModel::Servo, "servo"}}};
};

/// Steering gear (docs/model.md section 8).
struct SteeringGear {
  double rate = 0;       ///< rudder rate [rad/s], > 0
  double time_lag = 0;   ///< delay between order and motion [s], >= 0
  double max_angle = 0;  ///< largest rudder angle either side [rad], > 0
  SteeringModel model = SteeringModel::ConstantRate;
  double servo_time_constant = 1.0;  ///< T of the servo [s], > 0
};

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

/// The straight course every maneuver starts from (docs/model.md section 8.3; issue 5).
enum class InitialCondition {
  NeutralRudder,        ///< u = u0, v = r = 0, rudder at the neutral angle of f3 (1965, `--classic`)
  StraightEquilibrium,  ///< u = u0, r = 0, v and rudder from f2 = f3 = 0 (the default otherwise)
};
/// The names of InitialCondition in files, on the command line and in results.json (name_of, parse_name).
template <>
struct EnumNames<InitialCondition> {
  static constexpr std::array<EnumName<InitialCondition>, 2> table{
      {{InitialCondition::NeutralRudder, "neutral_rudder"},
       {InitialCondition::StraightEquilibrium, "straight_equilibrium"}}};
};

/// Units in which the report prints (those of the ship file).
struct DisplayUnits {
  bool imperial = false;  ///< feet, pounds, knots; otherwise metres, newtons, knots
  friend constexpr bool operator==(DisplayUnits, DisplayUnits) = default;
};
/// The ship file's report_units.
template <>
struct EnumNames<DisplayUnits> {
  static constexpr std::array<EnumName<DisplayUnits>, 2> table{
      {{DisplayUnits{true}, "imperial"}, {DisplayUnits{false}, "si"}}};
};

/// How the plots present the signs of angles (docs/plots.md). Inside shipman, and in
/// every number written, the signs are docs/conventions.md's whatever this says.
enum class PlotConvention {
  Internal,           ///< rudder + to port; heading, yaw rate and transfer + to starboard
  StarboardPositive,  ///< rudder + to starboard too (its sign reversed on the plots)
};
/// The names of PlotConvention in files, on the command line and in results.json (name_of, parse_name).
template <>
struct EnumNames<PlotConvention> {
  static constexpr std::array<EnumName<PlotConvention>, 2> table{
      {{PlotConvention::Internal, "internal"}, {PlotConvention::StarboardPositive, "starboard-positive"}}};
};

/// One unit things are shown in: how much SI one of it is, and its names.
struct DisplayUnit {
  double si = 1;               ///< SI per displayed unit (0.3048 m for ft)
  std::string_view name;       ///< as the HTML report, plots and study tables write it ("ft", "kN")
  /// As the 1965-style text report prints it: its capitals for the imperial units ("FT",
  /// "KNOTS"), the SI symbols for SI ("m", "kN", "kW", "t"), as "KN" would read as knots.
  std::string_view report_name;
};

/// The units of every quantity shown, for one choice of DisplayUnits: the one table the
/// text and HTML reports, the plots and the study summaries read.
struct DisplayUnitSet {
  bool imperial = false;
  DisplayUnit length;        ///< ft or m
  DisplayUnit speed;         ///< knots in either
  DisplayUnit force;         ///< lbf or kN
  DisplayUnit torque;        ///< lbf ft or kN m
  DisplayUnit power;         ///< hp or kW
  DisplayUnit displacement;  ///< long tons or tonnes
};

inline constexpr DisplayUnitSet kImperialDisplay{
    true,
    {units::kFoot, "ft", "FT"},
    {units::kKnot, "kn", "KNOTS"},
    {units::kPoundForce, "lbf", "LB"},
    {units::kPoundForce * units::kFoot, "lbf·ft", "LB*FT"},
    {units::kHorsepower, "hp", "HP"},
    {units::kLongTon, "long tons", "TONS"},
};
inline constexpr DisplayUnitSet kSiDisplay{
    false,
    {1.0, "m", "m"},
    {units::kKnot, "kn", "KNOTS"},
    {1e3, "kN", "kN"},
    {1e3, "kN·m", "kN*m"},
    {1e3, "kW", "kW"},
    {1000.0, "t", "t"},
};

/// The units `d` shows things in.
constexpr const DisplayUnitSet& display_units(DisplayUnits d) { return d.imperial ? kImperialDisplay : kSiDisplay; }

/// Everything about the ship and its model.
struct ShipData {
  std::string title;
  std::string identification;
  Particulars particulars;
  double approach_speed = 0;                ///< u0 [m/s]
  std::optional<PropulsionData> propulsion; ///< present: XU, XUU, XUUU, X0 are fitted
  SteeringGear steering;
  Coefficients coefficients;                ///< non-dimensional
  SpeedScaling scaling = SpeedScaling::ForwardSpeed;
  RigidBody rigid_body;                     ///< `[model] rigid_body`, mass_prime, xg_prime, iz_prime
  ModelForms forms;                         ///< `[rudder]` and `[propulsion]` beyond the 1965 forms
  /// `[model] type = "mmg"`: the MMG standard method's parameters (docs/mmg.md); the
  /// Abkowitz fields above (coefficients, propulsion, scaling, rigid_body, forms) are then unused.
  std::optional<MmgParameters> mmg;
  /// `[model] initial_condition` when the ship file gives it; unset, the prediction's
  /// options decide (PredictionOptions::initial_condition: the equilibrium, or the 1965
  /// neutral start with `--classic`).
  std::optional<InitialCondition> initial_condition;
  /// `[stopping]`: what the crash stop needs beyond the hull model (docs/stopping.md);
  /// unset, the crash stop is not run and IMO 5.5 is not assessed.
  std::optional<StoppingData> stopping;
  DisplayUnits display;
  std::optional<double> iz_prime;           ///< Iz' (non-dim); the same as rigid_body.iz
};

}  // namespace shipman
