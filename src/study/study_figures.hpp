#pragma once
// The figures of a study's plots (shipman/study/study_plots.hpp), one file per kind:
// study_figures.cpp (the swept inputs and the measures drawn), response_figures.cpp (a
// measure against an input, Monte-Carlo histograms), study_overlays.cpp (the cases'
// maneuvers overlaid); study_html.cpp writes report.html, study_plots.cpp draws them all.
// Private to the plots library.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "shipman/report/figure.hpp"
#include "shipman/study/results.hpp"

namespace shipman::study_figures {

/// An input that takes two or more numeric values over the cases: its column
/// (summary.csv's), the value of each case (in r.cases order) and the range.
struct SweptInput {
  InputColumn column;
  std::vector<std::optional<double>> values;
  double lo = 0, hi = 0;
  std::string label() const;       ///< "KEY [UNIT]", the axis and colour bar label
  std::string short_name() const;  ///< the key after its last dot
  std::string value_text(double v) const;  ///< "NAME=V UNIT"
  double t(double v) const { return hi > lo ? (v - lo) / (hi - lo) : 0.5; }  ///< v on [0, 1]
};

/// The inputs swept by the study's cases, in order of first appearance (Monte-Carlo around
/// cases or a grid: the points' inputs, not the sampled ones).
std::vector<SweptInput> swept_inputs(const StudyResults& r);

/// Monte-Carlo: the measures are drawn against the first this many sampled inputs.
inline constexpr std::size_t kMonteCarloInputs = 8;

/// The case's metric `name`; none when it has none or it was not measured.
std::optional<double> metric_of(const CaseResult& c, const std::string& name);

/// The metric's name without its unit suffix, and the axis label "name [unit]".
std::string metric_label(const std::string& metric, const DisplayUnits& display);

/// "+35", "-20": a rudder angle [rad] in degrees with its sign, for figure names.
std::string tag(double rad);

/// The measures drawn against the inputs: the report's key parameters (the 35 deg port
/// turn or the first turn, the first zig-zag, the spiral loop, C) and every IMO value;
/// for Monte-Carlo (unless `key_measures`) the histograms' parameters.
std::vector<std::string> response_metrics(const StudyResults& r, const std::vector<std::string>& histograms,
                                          bool key_measures = false);

/// The Monte-Carlo histograms drawn when the study names none: the tactical diameter and
/// advance of the 35 deg turn, the 20/20 zig-zag's first two overshoots (or the first ones).
std::vector<std::string> default_histograms(const StudyResults& r);

/// A measure against the swept input `axis` (with the IMO limit where the measure has
/// one; `length_varied`: the ship's length is an input, so no limit in L is drawn);
/// nothing when fewer than two cases measured it.
std::optional<Figure> response_figure(const StudyResults& r, const std::vector<SweptInput>& swept, std::size_t axis,
                                      const std::string& metric, bool length_varied);

/// Histogram of one metric over the samples, with the nominal value and the 5 and 95 %
/// percentiles marked; nothing when fewer than two samples measured it.
std::optional<Figure> histogram_figure(const StudyResults& r, const std::string& metric);

/// Overlays of the kept predictions: turning circles and their speed by rudder angle,
/// zig-zags and their speed by position, spirals (r and L/R), rpm against speed; coloured
/// by the first swept input that every case sets, else each case in its colour.
std::vector<Figure> overlay_figures(const StudyResults& r, const std::vector<SweptInput>& swept);

}  // namespace shipman::study_figures
