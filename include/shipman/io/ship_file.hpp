#pragma once
/// Reading a ship file (TOML, docs/ship-file.md) into validated, SI-unit plain data.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/model/ship.hpp"
#include "shipman/prediction.hpp"

namespace shipman {

struct ShipFile {
  ShipData ship;
  PredictionSpec maneuvers;            ///< from [maneuvers], or the 1965 standard set
  bool maneuvers_given = false;        ///< false when [maneuvers] is absent
  std::optional<Interpolation> interpolation;  ///< [open_water] interpolation, if given
  std::vector<std::string> warnings;   ///< plausible but suspicious data
};

/// Reads and validates a ship file. Throws InputError listing every problem found, each
/// with file, line and key; nothing is half-read.
ShipFile load_ship_file(const std::filesystem::path& path);

/// The same from text already in memory; `name` is used in messages.
ShipFile parse_ship_file(std::string_view text, const std::string& name);

}  // namespace shipman
