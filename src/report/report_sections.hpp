#pragma once
// The sections report.txt and report.html share, built once from a Prediction as
// labelled quantities (report/report_document.hpp); private to the report layer.

#include <cmath>
#include <string>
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

/// The rows of the ship's hull model: its model's hull_rows (report/hull_pages.hpp).
HullRows hull_rows(const Prediction& p, const HullModel& hull);

/// The steering gear (docs/ship-file.md, [steering]): rudder rate, time lag, maximum angle.
std::vector<Quantity> steering_rows(const Prediction& p);

/// The integrator and its step or tolerance, as report.txt's page 1 states it and as
/// report.html's header says it (as HTML).
Line integration_line(const Prediction& p);

/// Page 1, "Principal ship data": `hull`'s particulars, the steering gear, the
/// integration, the model's notes and the warnings.
Section ship_data_section(const Prediction& p, HullRows hull);

// What the sections of the hull models' own files share.
/// The display units of the ship file as quantity units, in both outputs' spellings.
struct ShownUnits {
  const DisplayUnitSet& set;
  explicit ShownUnits(const Prediction& p) : set(display_units(p.ship.display)) {}
  QuantityUnit length() const { return {set.length.si, std::string(set.length.report_name), std::string(set.length.name)}; }
  QuantityUnit area() const {
    return {set.length.si * set.length.si, std::string(set.length.report_name) + "**2",
            std::string(set.length.name) + "²"};
  }
  QuantityUnit volume() const {
    return {std::pow(set.length.si, 3), std::string(set.length.report_name) + "**3", std::string(set.length.name) + "³"};
  }
  QuantityUnit mass() const {
    return {set.displacement.si, std::string(set.displacement.report_name), std::string(set.displacement.name)};
  }
};

inline const QuantityUnit kNumber{1.0, "", ""};
inline const QuantityUnit kNewton{1.0, "N", "N"};

inline Quantity text_only(Quantity q) {
  q.target = Target::Text;
  return q;
}
inline Quantity html_only(Quantity q) {
  q.target = Target::Html;
  return q;
}


}  // namespace shipman::report
