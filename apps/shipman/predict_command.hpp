#pragma once
// The `predict` and `imo` subcommands of the shipman CLI (docs/cli.md): their arguments,
// and the run, which builds a PredictionRequest (shipman/pipeline.hpp) from them and
// writes or prints what comes out.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace shipman::cli {

/// The arguments of `predict`, and of `imo` (imo_only), as given.
struct PredictArgs {
  std::string ship_file;
  std::vector<std::string> settings;   ///< --set KEY=VALUE, in order
  std::vector<std::string> maneuvers;  ///< --maneuvers NAME,...; empty: every family the spec has
  std::string output_dir;
  bool classic = false;
  std::string integrator;
  double step = 1.0;
  double rel_tol = 1e-9;
  double max_step = 5.0;
  std::string interpolation;
  std::string initial_rudder;
  std::string printed_distances;
  std::string history_interval;        ///< "" (default), "step" or seconds
  std::string plot_convention;
  std::vector<double> turning_rudders;
  std::vector<double> turning_circles;
  std::vector<std::string> zigzags;
  std::vector<double> spiral_dsm, spiral_dsmd;
  double spiral_max_step_time = 0;
  bool no_spiral = false;
  bool no_imo = false;
  std::vector<double> pull_outs;
  std::vector<double> reverse_spiral;  ///< FROM,TO,STEP [deg/s]
  bool no_reverse_spiral = false;
  bool no_pull_out = false;
  bool no_stopping = false;
  bool no_plots = false;
  bool imo_only = false;               ///< `shipman imo`: the IMO maneuvers and table only
  bool json = false;
  bool quiet = false;
};

/// Registers `predict` on `app`, its values going to `args` (which must outlive the parse).
CLI::App* add_predict_command(CLI::App& app, PredictArgs& args);

/// Registers `imo` on `app`, its values going to `args`, which it marks imo_only.
CLI::App* add_imo_command(CLI::App& app, PredictArgs& args);

/// The first option given to `cmd` that the run would ignore, as a message ("" when none):
/// the outputs' options without -o, --json with -o, and the other integrator's settings.
std::string ignored_options(const CLI::App& cmd, const PredictArgs& args);

/// Runs `predict` (or `imo`): the exit code 0, or 4 when a maneuver failed. Input and
/// output errors are thrown, for main() to map.
int run_predict(const PredictArgs& args);

}  // namespace shipman::cli
