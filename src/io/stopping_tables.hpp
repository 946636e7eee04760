#pragma once
// The ship file's [stopping] tables (docs/ship-file.md section 7, docs/stopping.md): what
// the crash stop needs beyond the hull model. Private to the library.

#include <optional>
#include <vector>
#include <toml++/toml.h>

#include "io/toml_reader.hpp"
#include "shipman/model/ship.hpp"

namespace shipman {

/// What the hull model gives the crash stop (docs/stopping.md): its propeller, water, draft
/// and resistance R(u). One stop_from_hull overload per HullData alternative, in the model's
/// own reader file (ship_hull_abkowitz.cpp, ship_hull_mmg.cpp).
struct StopFromHull {
  std::optional<double> diameter;          ///< D [m]; unset: missing from the file
  std::optional<double> wake_fraction;     ///< w; unset: missing
  std::optional<double> thrust_deduction;  ///< t; unset: missing
  int propeller_count = 1;
  std::optional<double> water_density;    ///< rho [kg/m^3]
  std::optional<double> mean_draft;       ///< [m]; unset: [stopping] draft is required
  const char* pitch_ratio_missing = "";   ///< the message when no P/D is given
  std::vector<double> resistance_speeds;  ///< u [m/s] of R(u); empty: none
  std::vector<double> resistance;         ///< R [N]
  const char* resistance_missing = "";    ///< the message when there is no R(u)
};

/// What the rest of the file gave that [stopping] builds on.
struct StoppingContext {
  const ShipData* ship = nullptr;  ///< read so far: particulars, approach, the model's data
  StopFromHull hull;               ///< from the model's data
};

namespace ship_reader {
struct Reader;
StopFromHull stop_from_hull(const Reader& r, const AbkowitzData& data);
StopFromHull stop_from_hull(const Reader& r, const MmgParameters& data);
}  // namespace ship_reader

/// Reads [stopping], [stopping.propeller] and [stopping.engine] of `root`; nothing when the
/// file has no [stopping]. Problems go to `d`: what the tables must give (keys, a bundled
/// series or the coefficients, the engine's type) found while reading, and the ranges of
/// the values read, which are validate(const StoppingData&, const ShipData&)'s
/// (shipman/model/validate.hpp), placed at the line of their key.
std::optional<StoppingData> read_stopping_tables(toml_reader::Problems& d, toml_reader::Section& top,
                                                 const toml::table& root, const StoppingContext& ctx);

}  // namespace shipman
