#pragma once
// Building the cases of a study: the overrides a case makes to the base ship file, the
// case built from them by the ship-file loader itself, and the loader's problems moved
// to the line of the study file that set the value. Private to the study module.

#include <cstddef>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "io/toml_reader.hpp"
#include "io/toml_text.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/study/study.hpp"
#include "study/study_options.hpp"
#include "io/toml_path.hpp"

namespace shipman::study_detail {

using namespace toml_path;  // Path, parse_path, set_path ... (src/io/toml_path.hpp)

using toml_reader::Problems;

/// One value a case sets.
struct Override {
  std::string key;  ///< as written ("coefficients.NRDOT")
  Path path;
  toml::table holder;  ///< holder["v"] is the value
  int line = 0;        ///< in the study file
  StudyInput input;
  const toml::node& value() const { return *holder.get("v"); }
};

Override make_override(const std::string& key, Path path, const toml::node& value, int line);

/// Leaves of a `set` table as overrides: nested tables (dotted keys) are walked, anything
/// else (numbers, strings, arrays, ...) is one value.
void flatten(Problems& P, const toml::table& t, const std::string& prefix, std::vector<Override>& out);

struct NamedCase {
  std::string name;
  int line = 0;
  std::vector<Override> overrides;
};

struct GridAxis {
  std::string key;
  int line = 0;
  std::vector<Override> values;  ///< one override per grid value
};

struct Context {
  std::string study_name;
  std::string base_name;
  const toml::table* study_root = nullptr;
  const toml::table* base_table = nullptr;  ///< with the study's [maneuvers] in place
  const ShipFile* base = nullptr;
  bool study_maneuvers = false;
  std::vector<std::string> base_warnings;  ///< without their locations
  StudyOptions options;  ///< [options]
};

using toml_text::strip_location;

/// Builds one case; its problems go to `problems` (relocated, labelled with the case).
StudyCase build_case(const Context& c, std::size_t index, const std::string& name, CaseRole role,
                     const std::vector<Override>& overrides, std::vector<InputProblem>& problems);

/// The same problem in many cases (a grid over a bad key) once, with the number of
/// other cases that have it.
std::vector<InputProblem> once_each(const std::vector<InputProblem>& problems);

}  // namespace shipman::study_detail
