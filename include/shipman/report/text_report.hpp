#pragma once
/// The prediction report in the layout of the 1965 report's pages 1-10 and the pages
/// shipman adds after them, in the ship file's units (docs/report.md).

#include <string>
#include <utility>
#include <vector>

#include "shipman/prediction/results.hpp"

namespace shipman {

std::string text_report(const Prediction& p);

/// Where the prediction came from, as (label, value) rows in that order: shipman version,
/// date (UTC), ship file, its SHA-256, command line, integrator with its tolerance. A row
/// whose value is not known (a library user's prediction has no command line) is left out.
/// report.txt prints them under its contents, report.html in its provenance section.
std::vector<std::pair<std::string, std::string>> provenance_rows(const Prediction& p);

/// The integrator and its tolerance or step, in words ("adaptive Dormand-Prince 5(4),
/// rel_tol 1e-09, abs_tol 1e-09, max_step 5 s").
std::string integrator_description(const IntegratorOptions& o);

/// The IMO page: L, V and L/V, one line per criterion (value, limit, margin, verdict;
/// lengths in ship lengths L), the notes, the verdict, and the measures of the IMO
/// maneuvers (initial turning, zig-zag overshoots). `imperial` prints lengths in feet.
std::string imo_table(const ImoResult& imo, bool imperial);

}  // namespace shipman
