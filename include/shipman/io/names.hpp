#pragma once
/// The names of shipman's enums as they are written in ship and study files, on the
/// command line and in results.json: one table per enum, read both ways. Every reader
/// (ship-file loader, study loader, CLI) and writer (results.json, reports) uses these.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/analysis/trajectory_analysis.hpp"
#include "shipman/maneuver/simulator.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/prediction/options.hpp"
#include "shipman/propulsion/open_water.hpp"

namespace shipman {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

/// `EnumNames<E>::table`: every value of E with its name, in the order messages list them.
template <class E>
struct EnumNames;

template <>
struct EnumNames<Interpolation> {
  static constexpr std::array<EnumName<Interpolation>, 5> table{{{Interpolation::QuarticInJ2, "quartic-in-J2"},
                                                                 {Interpolation::Linear, "linear"},
                                                                 {Interpolation::Lagrange3, "lagrange3"},
                                                                 {Interpolation::Lagrange4, "lagrange4"},
                                                                 {Interpolation::NaturalSpline, "natural-spline"}}};
};
template <>
struct EnumNames<RigidBodyTerms> {
  static constexpr std::array<EnumName<RigidBodyTerms>, 2> table{
      {{RigidBodyTerms::Included, "included"}, {RigidBodyTerms::Separate, "separate"}}};
};
template <>
struct EnumNames<SpeedScaling> {
  static constexpr std::array<EnumName<SpeedScaling>, 2> table{
      {{SpeedScaling::ForwardSpeed, "forward_speed"}, {SpeedScaling::TotalSpeed, "total_speed"}}};
};
template <>
struct EnumNames<IntegratorKind> {
  static constexpr std::array<EnumName<IntegratorKind>, 2> table{
      {{IntegratorKind::Adaptive, "adaptive"}, {IntegratorKind::Classic, "classic"}}};
};
template <>
struct EnumNames<SteeringModel> {
  static constexpr std::array<EnumName<SteeringModel>, 2> table{
      {{SteeringModel::ConstantRate, "constant_rate"}, {SteeringModel::Servo, "servo"}}};
};
template <>
struct EnumNames<InitialCondition> {
  static constexpr std::array<EnumName<InitialCondition>, 2> table{
      {{InitialCondition::NeutralRudder, "neutral_rudder"},
       {InitialCondition::StraightEquilibrium, "straight_equilibrium"}}};
};
template <>
struct EnumNames<InitialRudder> {
  static constexpr std::array<EnumName<InitialRudder>, 2> table{
      {{InitialRudder::Neutral, "exact"}, {InitialRudder::NeutralRounded, "rounded"}}};
};
template <>
struct EnumNames<PrintedDistances> {
  static constexpr std::array<EnumName<PrintedDistances>, 2> table{
      {{PrintedDistances::Rounded, "rounded"}, {PrintedDistances::Truncated, "truncated"}}};
};
template <>
struct EnumNames<PlotConvention> {
  static constexpr std::array<EnumName<PlotConvention>, 2> table{
      {{PlotConvention::Internal, "internal"}, {PlotConvention::StarboardPositive, "starboard-positive"}}};
};
template <>
struct EnumNames<EventLocation> {
  static constexpr std::array<EnumName<EventLocation>, 2> table{
      {{EventLocation::Interpolated, "interpolated"}, {EventLocation::FirstSample, "first_step_reached"}}};
};

/// The ship file's report_units.
template <>
struct EnumNames<DisplayUnits> {
  static constexpr std::array<EnumName<DisplayUnits>, 2> table{
      {{DisplayUnits{true}, "imperial"}, {DisplayUnits{false}, "si"}}};
};

/// The name of `value` ("" for a value not in the table: a bug).
template <class E>
constexpr std::string_view name_of(E value) {
  for (const auto& e : EnumNames<E>::table)
    if (e.value == value) return e.name;
  return "";
}

/// The value named `name`, or nothing.
template <class E>
constexpr std::optional<E> parse_name(std::string_view name) {
  for (const auto& e : EnumNames<E>::table)
    if (e.name == name) return e.value;
  return std::nullopt;
}

/// Every name of E, in table order (for "expected one of ..." and CLI choices).
template <class E>
std::vector<std::string> names_of() {
  std::vector<std::string> out;
  for (const auto& e : EnumNames<E>::table) out.emplace_back(e.name);
  return out;
}

}  // namespace shipman
