#pragma once
// report.txt being written (docs/report.md): its units, its pages, and the functions that
// write one part of it each (text_report_*.cpp); private to the report layer.

#include <string>
#include <utility>
#include <vector>

#include "report/report_document.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/prediction/results.hpp"

namespace shipman::text {

/// Units of the printed report: the display-unit table (shipman/model/ship.hpp) in the
/// report's own spelling, forces and torques imperial in units of 1e5 as XPMC printed them.
struct Printing {
  bool imperial;
  double length;  // SI per printed length unit
  std::string length_name;
  double force;  // SI per printed force unit (1e5 lb, or kN)
  std::string force_name;
  double torque;
  std::string torque_name;
  double power;
  std::string power_name;
  explicit Printing(bool imp) : Printing(display_units(DisplayUnits{imp})) {}
  explicit Printing(const DisplayUnitSet& u)
      : imperial(u.imperial),
        length(u.length.si),
        length_name(u.length.report_name),
        force(u.imperial ? 1e5 * u.force.si : u.force.si),
        force_name(u.imperial ? "*10-5 " + std::string(u.force.report_name) : std::string(u.force.report_name)),
        torque(u.imperial ? 1e5 * u.force.si * u.length.si : u.torque.si),
        torque_name(u.imperial ? "*10-5 " + std::string(u.torque.report_name) : std::string(u.torque.report_name)),
        power(u.power.si),
        power_name(u.power.report_name) {}
};

/// The pages, each headed by the title and its number, joined by form feeds.
class Pages {
 public:
  explicit Pages(std::string title) : title_(std::move(title)) {}
  /// Starts a page and returns its number.
  int begin();
  void line(const std::string& s) { pages_.back() += s + "\n"; }
  std::string join() const;
  std::size_t count() const { return pages_.size(); }

 private:
  std::string title_;
  std::vector<std::string> pages_;
};

/// The report being written: the prediction, its units, its pages and contents.
struct TextReport {
  explicit TextReport(const Prediction& prediction);
  const Prediction& p;
  const Printing pr;
  const bool at_steps;   ///< events at the first step reached (EventLocation::FirstSample)
  const bool truncated;  ///< PrintedDistances::Truncated: XPMC's whole units
  const int decimals;    ///< of distances (report/distance_decimals.hpp); 0 when truncated
  Pages pages;
  std::vector<std::pair<std::string, int>> contents;  ///< (entry, page)

  /// Starts a page listed in the contents as `entry`.
  void begin(const std::string& entry) { contents.emplace_back(entry, pages.begin()); }
  /// A document section on a page of its own.
  void section(const report::Section& s);
  /// The lines of `block` (separated by newlines, no newline at its end).
  void lines(const std::string& block);
};

/// A coefficient in units of 1e-5 as the report prints it: "-1160.4E-5".
std::string e5(double v);
std::string upper(std::string s);

// Page 2 (text_report_ship.cpp).
void xfit_page(TextReport& r);
void thrust_polynomial_page(TextReport& r, const AbkowitzModel& model);
// Page 3: the model's coefficients or parameters, then the stability roots (text_report_ship.cpp).
void coefficients_page(TextReport& r, const HullModel& hull);

// Pages 4-10 and the maneuvers after them (text_report_maneuvers.cpp).
void turning_parameters_page(TextReport& r);
void turning_circle_pages(TextReport& r);
void zigzag_pages(TextReport& r);
void spiral_pages(TextReport& r);
void pull_out_page(TextReport& r);
void reverse_spiral_pages(TextReport& r);

// The crash stop and the IMO page (text_report_stopping.cpp).
void crash_stop_pages(TextReport& r);
void imo_page(TextReport& r);

}  // namespace shipman::text
