#pragma once
/// The MMG parameters of a ship as a list, one row per number: the ship-file key it is
/// given under (docs/ship-file.md, the [mmg] tables), the paper's symbol, the value in SI
/// units (or the paper's non-dimensional prime), and its unit. The reports' parameter
/// tables and results.json's `mmg` block are written from it, so the three agree.

#include <array>
#include <string_view>
#include <vector>

#include "shipman/core/enum_names.hpp"
#include "shipman/model/mmg.hpp"

namespace shipman {

/// Which part of the model a parameter belongs to, in the order the reports group them.
enum class MmgParameterGroup { Ship, AddedMass, Hull, Propeller, Rudder };
/// The group's heading in the reports (name_of).
template <>
struct EnumNames<MmgParameterGroup> {
  static constexpr std::array<EnumName<MmgParameterGroup>, 5> table{{{MmgParameterGroup::Ship, "SHIP"},
                                                                     {MmgParameterGroup::AddedMass, "ADDED MASS"},
                                                                     {MmgParameterGroup::Hull, "HULL"},
                                                                     {MmgParameterGroup::Propeller, "PROPELLER"},
                                                                     {MmgParameterGroup::Rudder, "RUDDER"}}};
};

struct MmgParameterRow {
  MmgParameterGroup group;
  std::string_view table;   ///< the ship-file table: "mmg", "mmg.hull", "mmg.propeller", "mmg.rudder"
  std::string_view key;     ///< the key in that table: "Y_v"; K_T's three rows share "K_T"
  std::string_view symbol;  ///< the paper's symbol, ASCII: "Y'_v", "k_0"; "C_2+" is C_2 for beta_P > 0
  double value;             ///< SI, or non-dimensional as the paper gives it
  std::string_view unit;    ///< "m", "m3", "m2", "rev/s"; "" when non-dimensional
  std::string_view json_suffix;  ///< results.json's unit suffix: "_m", "_m3", "_m2", "_rev_s" or ""
};

/// Every parameter of `p`, the groups in the enum's order. `revolutions` is the n_P used
/// (given or solved, MmgModel::revolutions()); the row is the last of the propeller's.
std::vector<MmgParameterRow> mmg_parameter_rows(const MmgParameters& p, double revolutions);

/// name_of(g): the group's heading in the reports, "HULL", "ADDED MASS", ...
std::string_view mmg_group_name(MmgParameterGroup g);

}  // namespace shipman
