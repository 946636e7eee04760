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
  bool mmg = false;         ///< `[model] type = "mmg"`
};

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
