#pragma once
/// The names of shipman's enums as they are written in ship and study files, on the
/// command line and in results.json: one table per enum (EnumNames<E>), read both ways by
/// name_of, parse_name and names_of (shipman/core/enum_names.hpp). Each table sits beside
/// its enum; this header includes them all, for every reader (ship-file loader, study
/// loader, CLI) and writer (results.json, reports).

#include <array>

#include "shipman/analysis/trajectory_analysis.hpp"
#include "shipman/maneuver/simulator.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/prediction/options.hpp"
#include "shipman/propulsion/open_water.hpp"

namespace shipman {

// IntegratorKind's table is here until it moves beside the enum in shipman/maneuver/simulator.hpp.
template <>
struct EnumNames<IntegratorKind> {
  static constexpr std::array<EnumName<IntegratorKind>, 2> table{
      {{IntegratorKind::Adaptive, "adaptive"}, {IntegratorKind::Classic, "classic"}}};
};

}  // namespace shipman
