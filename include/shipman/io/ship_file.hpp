#pragma once
/// Reading a ship file (TOML, docs/ship-file.md) into validated, SI-unit plain data.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "shipman/core/errors.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/prediction/spec.hpp"
#include "shipman/propulsion/open_water.hpp"

namespace shipman {

struct ShipFile {
  ShipData ship;
  PredictionSpec maneuvers;            ///< from [maneuvers], or the 1965 standard set
  bool maneuvers_given = false;        ///< false when [maneuvers] is absent
  std::optional<Interpolation> interpolation;  ///< [open_water] interpolation, if given
  std::vector<std::string> warnings;   ///< plausible but suspicious data
  std::map<std::string, int> key_lines;  ///< line of every key read ("open_water.J" -> 41)
  /// Keys whose values were set from outside the file, and by what: ("coefficients.NRDOT",
  /// "--set") (shipman/io/ship_overrides.hpp). Problems about them are reported there.
  std::vector<std::pair<std::string, std::string>> set_keys;
  std::string sha256;                  ///< of the bytes load_ship_file read (empty from parse_ship_file)
};

/// `e` with the line of each problem filled in from `file.key_lines` where it was unknown
/// (for problems found after loading, e.g. by the X fit); a problem about a value set from
/// outside the file is reported where it was set (`file.set_keys`).
InputError with_lines(const InputError& e, const ShipFile& file);

/// Reads and validates a ship file. Throws InputError listing every problem found, each
/// with file, line and key; nothing is half-read.
ShipFile load_ship_file(const std::filesystem::path& path);

/// The same from text already in memory; `name` is used in messages.
ShipFile parse_ship_file(std::string_view text, const std::string& name);

}  // namespace shipman
