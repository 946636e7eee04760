#pragma once
/// How a prediction runs (docs/cli.md, docs/study.md section 1.2): PredictionOptions, its
/// enums and the options of the 1965 program. Data only; predict() is shipman/prediction.hpp.

#include "shipman/analysis/trajectory_analysis.hpp"
#include "shipman/core/enum_names.hpp"
#include "shipman/maneuver/simulator.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/propulsion/open_water.hpp"

namespace shipman {

/// The rudder angle every maneuver starts from (docs/model.md section 8.3).
enum class InitialRudder {
  Neutral,         ///< the exact root of f3 = 0 on the straight course
  NeutralRounded,  ///< that root rounded to 0.1 deg, as XPMC printed it (1.2 deg for the MARINER)
};
/// The names of InitialRudder in files, on the command line and in results.json (name_of, parse_name).
template <>
struct EnumNames<InitialRudder> {
  static constexpr std::array<EnumName<InitialRudder>, 2> table{
      {{InitialRudder::Neutral, "exact"}, {InitialRudder::NeutralRounded, "rounded"}}};
};

/// How the text and HTML reports print the distances of the turning-parameter table.
enum class PrintedDistances {
  Rounded,    ///< to the nearest whole unit
  Truncated,  ///< toward zero, as XPMC printed them (docs/report.md); the steady radius is rounded
};
/// The names of PrintedDistances in files, on the command line and in results.json (name_of, parse_name).
template <>
struct EnumNames<PrintedDistances> {
  static constexpr std::array<EnumName<PrintedDistances>, 2> table{
      {{PrintedDistances::Rounded, "rounded"}, {PrintedDistances::Truncated, "truncated"}}};
};

/// How the CSV and results.json time histories are sampled (docs/results.md section 5).
struct HistoryOptions {
  /// [s] > 0: one sample at t = 0, S, 2S, ... up to the run's end, from the integration
  /// (the adaptive integrator's interpolant; with the classic integrator a whole multiple
  /// of its step, the steps themselves); 0: every recorded sample.
  double interval = 0;
  /// The same for the reverse spiral, whose every-step history is long (15 MB); with the
  /// classic integrator rounded to a whole number of steps.
  double reverse_spiral_interval = 1;
};

struct PredictionOptions {
  IntegratorOptions integrator;
  Interpolation interpolation = Interpolation::QuarticInJ2;
  InitialRudder initial_rudder = InitialRudder::Neutral;  ///< for the NeutralRudder start
  /// The start when the ship file does not name one (docs/model.md section 8.3): the
  /// straight-course equilibrium; classic_1965_options() sets the 1965 neutral start.
  /// `InitialRudder::NeutralRounded` asks for the neutral start too.
  InitialCondition initial_condition = InitialCondition::StraightEquilibrium;
  EventLocation events = EventLocation::Interpolated;  ///< how page-4 events are dated
  PrintedDistances printed_distances = PrintedDistances::Rounded;  ///< report style of page 4
  /// predict() refuses a prediction whose histories could take more memory than this
  /// (estimate_work, shipman/work_estimate.hpp) [bytes]; the CLI sets it from
  /// SHIPMAN_MEMORY_LIMIT_GB (docs/cli.md).
  double memory_limit_bytes = 8e9;
  HistoryOptions history;                                 ///< sampling of the written histories
  PlotConvention plot_convention = PlotConvention::Internal;  ///< signs of the rudder on the plots
};

/// The options that reproduce the 1965 program: the classic integrator with dt = 1 s,
/// events at the first step reached, the 1965 start (v = r = 0, the rudder at the computed
/// neutral angle, docs/model.md section 8.3), and page-4 distances truncated as XPMC
/// printed them.
PredictionOptions classic_1965_options();

}  // namespace shipman
