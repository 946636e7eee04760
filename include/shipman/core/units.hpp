#pragma once
/// Units. shipman computes internally in SI: metres, seconds, kilograms, newtons,
/// radians. Feet, knots, degrees, horsepower and rpm exist only at the edges (ship file,
/// report, CLI) and are converted with the constants of this header, nowhere else.
/// The report's own constants (1 kn = 1.6878 ft/s, 1 hp = 550 ft lb/s) agree with these
/// exact definitions to 6e-6; see docs/conventions.md. The units of the model: docs/model.md
/// section 1; of the ship file: docs/ship-file.md section 1.

#include <array>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>

#include "shipman/core/enum_names.hpp"

namespace shipman::units {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kFoot = 0.3048;                 ///< m
inline constexpr double kKnot = 1852.0 / 3600.0;        ///< m/s
inline constexpr double kPoundForce = 4.4482216152605;  ///< N
inline constexpr double kSlug = kPoundForce / kFoot;    ///< kg (lbf s^2/ft)
inline constexpr double kHorsepower = 550.0 * kFoot * kPoundForce;  ///< W (550 ft lbf/s)
inline constexpr double kLongTon = 1016.0469088;        ///< kg
inline constexpr double kDegree = kPi / 180.0;          ///< rad
inline constexpr double kRpm = 1.0 / 60.0;              ///< rev/s

constexpr double deg(double radians) { return radians / kDegree; }
constexpr double rad(double degrees) { return degrees * kDegree; }

/// Dimension of a quantity read from a file, for unit checking at the edges.
enum class Dimension {
  Length, Speed, Power, Density, Mass, Time, Angle, AngularRate,
  Area,          ///< m2, ft2 (rudder area, resistance reference area)
  RotationRate,  ///< rev/s, rpm (propeller revolutions; SI here is rev/s, not rad/s)
  Volume,        ///< m3, ft3 (displacement volume)
  MomentOfInertia,  ///< kg*m2, t*m2, slug*ft2 (the shaft line's polar moment of inertia)
};

}  // namespace shipman::units

namespace shipman {
/// The names of Dimension in messages ("expected a length", name_of).
template <>
struct EnumNames<units::Dimension> {
  using D = units::Dimension;
  static constexpr std::array<EnumName<D>, 12> table{{{D::Length, "length"},
                                                      {D::Speed, "speed"},
                                                      {D::Power, "power"},
                                                      {D::Density, "density"},
                                                      {D::Mass, "mass"},
                                                      {D::Time, "time"},
                                                      {D::Angle, "angle"},
                                                      {D::AngularRate, "angular rate"},
                                                      {D::Area, "area"},
                                                      {D::RotationRate, "rotation rate"},
                                                      {D::Volume, "volume"},
                                                      {D::MomentOfInertia, "moment of inertia"}}};
};
}  // namespace shipman

namespace shipman::units {

/// name_of(d): the name of a dimension, for messages ("length", "speed", ...).
std::string_view dimension_name(Dimension d);

/// Factor that converts a value in `unit` to SI, or nothing when `unit` is not a known
/// unit of dimension `d`. Known units are listed by `known_units(d)`.
std::optional<double> to_si(Dimension d, std::string_view unit);

/// Comma-separated list of the unit names accepted for `d`, for error messages.
std::string known_units(Dimension d);

}  // namespace shipman::units
