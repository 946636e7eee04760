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
#include "shipman/model/hull_data.hpp"
#include "shipman/model/stopping_data.hpp"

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
  SteeringGear steering;
  /// The hull model's own data, the alternative `[model] type` names (model/hull_data.hpp):
  /// the Abkowitz coefficients with their propulsion and forms, or the MMG parameters.
  HullData model;
  /// `[model] initial_condition` when the ship file gives it; unset, the prediction's
  /// options decide (PredictionOptions::initial_condition: the equilibrium, or the 1965
  /// neutral start with `--classic`).
  std::optional<InitialCondition> initial_condition;
  /// `[stopping]`: what the crash stop needs beyond the hull model (docs/stopping.md);
  /// unset, the crash stop is not run and IMO 5.5 is not assessed.
  std::optional<StoppingData> stopping;
  DisplayUnits display;
  std::optional<double> iz_prime;           ///< Iz' (non-dim) of an Abkowitz ship; the same as its rigid_body.iz

  /// The model data if it is a `Data` (AbkowitzData, MmgParameters, ...), else nullptr: for
  /// a model's own code and tests; everything else reaches the model through std::visit.
  template <class Data>
  const Data* model_as() const { return std::get_if<Data>(&model); }
  template <class Data>
  Data* model_as() { return std::get_if<Data>(&model); }
};

/// The ship's thrust polynomial (`[propulsion] form = "thrust_polynomial"`, a form of the
/// Abkowitz model), or nullptr.
inline const ThrustPolynomialPropulsion* thrust_polynomial_of(const ShipData& ship) {
  const AbkowitzData* a = ship.model_as<AbkowitzData>();
  return a && a->forms.thrust_polynomial ? &*a->forms.thrust_polynomial : nullptr;
}
/// The resistance and propeller data the X coefficients are fitted from (`[resistance]`,
/// `[open_water]`, ... of an Abkowitz ship), or nullptr.
inline const PropulsionData* propulsion_of(const ShipData& ship) {
  const AbkowitzData* a = ship.model_as<AbkowitzData>();
  return a && a->propulsion ? &*a->propulsion : nullptr;
}

}  // namespace shipman
