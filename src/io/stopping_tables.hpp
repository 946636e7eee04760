#pragma once
// The ship file's [stopping] tables (docs/ship-file.md section 7, docs/stopping.md): what
// the crash stop needs beyond the hull model. Private to the library.

#include <optional>
#include <toml++/toml.h>

#include "io/toml_reader.hpp"
#include "shipman/model/ship.hpp"

namespace shipman {

/// What the rest of the file gave that [stopping] builds on.
struct StoppingContext {
  const ShipData* ship = nullptr;        ///< read so far: particulars, approach, propulsion or mmg
  std::optional<double> water_density;   ///< [particulars] water_density
  std::optional<double> wake_fraction;   ///< [propeller] (Abkowitz ships)
  std::optional<double> thrust_deduction;
};

/// Reads [stopping], [stopping.propeller] and [stopping.engine] of `root`; nothing when the
/// file has no [stopping]. Problems go to `d`: what the tables must give (keys, a bundled
/// series or the coefficients, the engine's type) found while reading, and the ranges of
/// the values read, which are validate(const StoppingData&, const ShipData&)'s
/// (shipman/model/validate.hpp), placed at the line of their key.
std::optional<StoppingData> read_stopping_tables(toml_reader::Problems& d, toml_reader::Section& top,
                                                 const toml::table& root, const StoppingContext& ctx);

}  // namespace shipman
