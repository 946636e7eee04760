#pragma once
/// Values set over a ship file from outside it: the CLI's `--set KEY=VALUE` (docs/cli.md).
/// The grammar and the checks are a study case's `set` (docs/study.md section 2): KEY is a
/// ship-file key (`coefficients.NRDOT`, `maneuvers.zigzag[0].rudder_deg`) or
/// `options.NAME`; the parsed file is changed and read again by the ship-file loader, so
/// every value is checked exactly as in the file.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/io/ship_file.hpp"
#include "shipman/prediction/options.hpp"

namespace shipman {

struct ShipSetting {
  std::string key;    ///< "coefficients.NRDOT", "maneuvers.zigzag[0].rudder_deg", "options.rtol"
  std::string value;  ///< a TOML value ("92.7", "true", "[5, 1, 5]", "\"20 kn\""); any other
                      ///< text is taken as a string ("20 kn", "diesel")
};

/// "KEY=VALUE" -> the setting. InputError naming `option` and the text when there is no
/// "=" or KEY is not a key.
ShipSetting parse_setting(std::string_view text, const std::string& option);

/// Reads the ship file at `path` with the ship-file `settings` applied (the `options.NAME`
/// ones are apply_option_settings'). A problem or warning about a value a setting gave is
/// reported as "OPTION: KEY: ..." (`option`, e.g. "--set"), others at the file's own line;
/// the result's `set_keys` lets with_lines() do the same for problems found later.
ShipFile load_ship_file(const std::filesystem::path& path, const std::vector<ShipSetting>& settings,
                        const std::string& option);

/// Applies the `options.NAME = VALUE` settings to `options`, with the names, values and
/// bounds of a study's [options] (docs/study.md section 1.2); `options.classic` first, as
/// it replaces them all. Throws InputError naming `option` and the key.
void apply_option_settings(PredictionOptions& options, const std::vector<ShipSetting>& settings,
                           const std::string& option);

}  // namespace shipman
