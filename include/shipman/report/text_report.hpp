#pragma once
/// The prediction report in the layout of the 1965 report's pages 1-10
/// (shared/spec/report-layout.md), in the ship file's units (docs/report.md).

#include <string>

#include "shipman/prediction.hpp"

namespace shipman {

std::string text_report(const Prediction& p);

}  // namespace shipman
