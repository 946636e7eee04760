#pragma once
/// The prediction report in the layout of the 1965 report's pages 1-10 and the pages
/// shipman adds after them, in the ship file's units (docs/report.md).

#include <string>

#include "shipman/prediction.hpp"

namespace shipman {

std::string text_report(const Prediction& p);

/// The IMO page: L, V and L/V, one line per criterion (value, limit, margin, verdict;
/// lengths in ship lengths L), the notes, the verdict, and the measures of the IMO
/// maneuvers (initial turning, zig-zag overshoots). `imperial` prints lengths in feet.
std::string imo_table(const ImoResult& imo, bool imperial);

}  // namespace shipman
