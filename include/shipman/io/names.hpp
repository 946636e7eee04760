#pragma once
/// The names of shipman's enums as they are written in ship and study files, on the
/// command line, in results.json and the reports: one table per enum (EnumNames<E>), read
/// both ways by name_of, parse_name and names_of (shipman/core/enum_names.hpp). Each table
/// sits beside its enum; this header includes those of the engine's layers, for every reader
/// (ship-file loader, study loader, CLI) and writer (results.json, reports). The study's
/// CaseRole, a layer above, has its table in shipman/study/study.hpp.

#include "shipman/analysis/imo.hpp"
#include "shipman/analysis/trajectory_analysis.hpp"
#include "shipman/core/units.hpp"
#include "shipman/io/mmg_parameter_list.hpp"
#include "shipman/maneuver/run_result.hpp"
#include "shipman/maneuver/simulator.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/prediction/options.hpp"
#include "shipman/propulsion/open_water.hpp"
#include "shipman/propulsion/thrust_polynomial.hpp"
#include "shipman/stopping/engine.hpp"
