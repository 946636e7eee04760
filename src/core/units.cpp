// Units and their names in files and messages (docs/model.md section 1, docs/ship-file.md
// section 1).
#include "shipman/core/units.hpp"

#include <array>
#include <utility>

namespace shipman::units {
namespace {

struct UnitEntry {
  Dimension dimension;
  std::string_view name;
  double factor;
};

constexpr std::array kUnits = {
    UnitEntry{Dimension::Length, "m", 1.0},
    UnitEntry{Dimension::Length, "ft", kFoot},
    UnitEntry{Dimension::Speed, "m/s", 1.0},
    UnitEntry{Dimension::Speed, "kn", kKnot},
    UnitEntry{Dimension::Speed, "ft/s", kFoot},
    UnitEntry{Dimension::Power, "W", 1.0},
    UnitEntry{Dimension::Power, "kW", 1000.0},
    UnitEntry{Dimension::Power, "hp", kHorsepower},
    UnitEntry{Dimension::Density, "kg/m3", 1.0},
    UnitEntry{Dimension::Density, "slug/ft3", kSlug / (kFoot * kFoot * kFoot)},
    UnitEntry{Dimension::Mass, "kg", 1.0},
    UnitEntry{Dimension::Mass, "t", 1000.0},
    UnitEntry{Dimension::Mass, "ton", kLongTon},
    UnitEntry{Dimension::Time, "s", 1.0},
    UnitEntry{Dimension::Angle, "deg", kDegree},
    UnitEntry{Dimension::Angle, "rad", 1.0},
    UnitEntry{Dimension::AngularRate, "deg/s", kDegree},
    UnitEntry{Dimension::AngularRate, "rad/s", 1.0},
    UnitEntry{Dimension::Area, "m2", 1.0},
    UnitEntry{Dimension::Area, "ft2", kFoot * kFoot},
    UnitEntry{Dimension::RotationRate, "rev/s", 1.0},
    UnitEntry{Dimension::RotationRate, "rpm", kRpm},
    UnitEntry{Dimension::Volume, "m3", 1.0},
    UnitEntry{Dimension::Volume, "ft3", kFoot * kFoot * kFoot},
    UnitEntry{Dimension::MomentOfInertia, "kg*m2", 1.0},
    UnitEntry{Dimension::MomentOfInertia, "t*m2", 1000.0},
    UnitEntry{Dimension::MomentOfInertia, "slug*ft2", kSlug * kFoot * kFoot},
};

}  // namespace

std::string_view dimension_name(Dimension d) { return name_of(d); }

std::optional<double> to_si(Dimension d, std::string_view unit) {
  for (const auto& e : kUnits)
    if (e.dimension == d && e.name == unit) return e.factor;
  return std::nullopt;
}

std::string known_units(Dimension d) {
  std::string out;
  for (const auto& e : kUnits) {
    if (e.dimension != d) continue;
    if (!out.empty()) out += ", ";
    out += '"';
    out += e.name;
    out += '"';
  }
  return out;
}

}  // namespace shipman::units
