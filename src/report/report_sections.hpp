#pragma once
// The sections report.txt and report.html share, built once from a Prediction as
// labelled quantities (report/report_document.hpp); private to the report layer.

#include <vector>

#include "report/report_document.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/prediction/results.hpp"

namespace shipman::report {

/// A hull model's rows of the ship-data section (page 1): its principal particulars and
/// the lines on how it is made non-dimensional.
struct HullRows {
  std::vector<Quantity> particulars;
  std::vector<Line> notes;
};

/// The particulars of an Abkowitz ship as the 1965 page 1 lists them.
HullRows hull_rows(const Prediction& p, const AbkowitzModel& model);
/// The particulars of an MMG ship (docs/mmg.md): the paper's symbols.
HullRows hull_rows(const Prediction& p, const MmgModel& mmg);
/// The rows of the ship's hull model: the one place that chooses between the two above.
HullRows hull_rows(const Prediction& p, const HullModel& hull);

/// The steering gear (docs/ship-file.md, [steering]): rudder rate, time lag, maximum angle.
std::vector<Quantity> steering_rows(const Prediction& p);

/// The integrator and its step or tolerance, as report.txt's page 1 states it and as
/// report.html's header says it (as HTML).
Line integration_line(const Prediction& p);

/// Page 1, "Principal ship data": `hull`'s particulars, the steering gear, the
/// integration, the model's notes and the warnings.
Section ship_data_section(const Prediction& p, HullRows hull);

/// Page 2 of an MMG ship: the self-propulsion point, the straight course at U0 with the
/// constant revolutions (Yasukawa & Yoshimura 2015, eqs. 8-15; docs/mmg.md).
Section self_propulsion_section(const Prediction& p, const MmgModel& mmg);

}  // namespace shipman::report
