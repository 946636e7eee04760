#pragma once
// The ship-file loader's parts (docs/ship-file.md): what the sections read, shared
// between them, and the readers of the tables that have a file of their own
// (ship_coefficients.cpp, ship_propulsion.cpp, ship_maneuvers.cpp); src/io/ship_file.cpp
// reads the other sections and drives them. Private to the library.

#include <map>
#include <optional>
#include <set>
#include <string>
#include <toml++/toml.h>

#include "io/toml_reader.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/coefficients.hpp"

namespace shipman::ship_reader {

using toml_reader::Problems;
using toml_reader::Section;

/// What the sections read, shared between them.
struct Reader {
  Reader(const toml::table& table, Problems& problems) : root(table), d(problems), top(problems, &table, "", 1) {}
  const toml::table& root;
  Problems& d;
  Section top;  ///< the file's top level: knows every section read
  ShipFile out;
  std::optional<double> rho, wake, thrust_deduction;  ///< kept for the X fit
  double scale = 1.0;       ///< model.coefficient_scale
  std::set<Monomial> given; ///< coefficients present in the file
  std::map<Monomial, std::string> written_as;  ///< each coefficient's identifier as written
  std::string speed_unit, power_unit;  ///< of the EHP table
};

/// The Abkowitz data being read: for the readers of the Abkowitz model's tables only, once
/// `[model] type` has chosen it.
inline AbkowitzData& abkowitz_data(Reader& r) { return std::get<AbkowitzData>(r.out.ship.model); }

/// Each hull model's part of the ship file, one overload per HullData alternative in the
/// model's own file (ship_hull_abkowitz.cpp, ship_hull_mmg.cpp): its keys of [model]
/// (`s`, before s.finish()), the tables of the file's top level it reads before [approach]
/// (the Abkowitz [propeller]) and its own tables after [steering].
void read_model_keys(Reader& r, Section& s, AbkowitzData& data);
void read_model_propeller(Reader& r, AbkowitzData& data);
void read_model_tables(Reader& r, AbkowitzData& data);
void read_model_keys(Reader& r, Section& s, MmgParameters& data);
void read_model_propeller(Reader& r, MmgParameters& data);
void read_model_tables(Reader& r, MmgParameters& data);

/// [propeller]: count, diameter, P/D, area ratio, w and t (ship_file.cpp).
void read_propeller(Reader& r);

/// [coefficients]: the Abkowitz model's non-dimensional coefficients (ship_coefficients.cpp).
void read_coefficients(Reader& r);

/// [propulsion], [resistance], [open_water], [power_plant]: the X fit's data or the thrust
/// polynomial (ship_propulsion.cpp).
void read_propulsion(Reader& r);

/// [rudder]: the rudder's inflow (docs/propulsion-forms.md section 2; ship_propulsion.cpp).
void read_rudder(Reader& r);

/// [maneuvers], or the 1965 standard set (ship_maneuvers.cpp).
void read_maneuvers(Reader& r);

}  // namespace shipman::ship_reader
