#pragma once
/// Running a study and what comes out (docs/study.md): the key parameters of each case,
/// the summary table, Monte-Carlo statistics, the study report, and the merge of shards.
///
/// Everything in the summary is a function of the cases' results sorted by case index,
/// so it does not depend on the number of threads, and shards merged give the summary of
/// a single run byte for byte.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "shipman/core/provenance.hpp"
#include "shipman/prediction.hpp"
#include "shipman/study/study.hpp"

namespace shipman {

/// A named key parameter of one case; empty when not measured (failed or not reached).
using Metric = std::pair<std::string, std::optional<double>>;

/// The key parameters of a prediction, in a fixed order, each name carrying its unit as a
/// suffix as in results.json (docs/study.md lists them): stability, each turn of the
/// turning-parameter table and each turning circle (advance, transfer, tactical diameter,
/// steady radius, speed and speed loss, rpm at the final speed), each zig-zag (first and
/// second overshoot, period, time to the first execute, lowest speed), the spiral (loop
/// width and height, r and L/R at the end rudders) and the IMO criteria (value, and pass
/// as 1 or 0).
std::vector<Metric> case_metrics(const Prediction& p);

/// Width and height of a spiral's hysteresis loop. At each rudder angle run both going
/// down and coming up, the two steady yaw rates are compared; the loop is the range of
/// angles where they differ by more than `tolerance` [rad/s]. Its width [rad] extends half
/// a step beyond the outermost differing angles; its height is the largest difference
/// [rad/s] (and in L/R). All zero when the sweeps agree everywhere.
struct SpiralLoop {
  double width = 0;
  double height = 0;
  double height_l_over_r = 0;
};
SpiralLoop spiral_loop(const std::vector<SpiralPoint>& points, double length,
                       double tolerance = 0.01 * 3.141592653589793 / 180);

/// How one case ended.
struct CaseResult {
  std::size_t index = 0;
  std::string name;
  CaseRole role = CaseRole::Base;
  std::string status;   ///< "ok", "failed" (a maneuver failed or the prediction threw), "invalid"
  std::string message;  ///< why, for "failed" and "invalid"
  std::vector<StudyInput> inputs;
  std::vector<Metric> metrics;
  std::string results_file;  ///< relative to the output directory; "" when not written
  /// The whole prediction, kept only when asked (overlay plots, tests).
  std::shared_ptr<const Prediction> prediction;
};

/// The results of a study run, a shard, or a merge.
struct StudyResults {
  // What the study is (copied from Study; checked equal by the merge).
  std::string title, description, file, base_file, ship_title, kind, fingerprint;
  DisplayUnits display;
  double length = 0, approach_speed = 0;
  double coefficient_scale = 1;  ///< the base file's model.coefficient_scale
  std::optional<std::uint64_t> seed;
  std::size_t sample_count = 0;
  std::vector<std::string> sampling;
  std::vector<std::string> histograms;
  std::size_t overlay_limit = 24;  ///< the study's [output] overlay_limit: overlays only up to this many cases
  std::size_t total_cases = 0;  ///< cases of the whole study
  unsigned shard_index = 0, shard_count = 1;  ///< which cases these are (1 shard: all)
  std::vector<CaseResult> cases;  ///< sorted by index
  /// The run (or merge) that wrote these results: version, date, command line; the study
  /// file with its SHA-256 as input; base_sha256 that of the base ship file.
  Provenance provenance;
  std::string base_sha256;
  /// True when `cases` holds every case of the study (a single run or a full merge).
  bool complete() const { return cases.size() == total_cases; }
};

/// Progress after each case (for a progress bar).
struct StudyProgress {
  std::size_t done = 0, total = 0, failed = 0;
  double elapsed = 0;  ///< [s]
  const CaseResult* last = nullptr;
};

struct StudyRunOptions {
  unsigned jobs = 0;  ///< worker threads; 0: std::thread::hardware_concurrency()
  unsigned shard_index = 0, shard_count = 1;  ///< run cases with index % count == index
  /// When not empty, each case's results.json is written to
  /// output_dir / "cases" / "NNNN_name" / "results.json" by the worker that ran it.
  std::filesystem::path output_dir;
  bool keep_predictions = false;  ///< keep each case's Prediction in CaseResult
  /// Called after each case, from a worker thread, one call at a time.
  std::function<void(const StudyProgress&)> progress;
};

/// Runs the cases of `study` (those of the shard) on a pool of `jobs` threads. Each case
/// is independent: its own ship data, model and simulator. A case whose maneuver diverges
/// or whose prediction throws is "failed" with its reason; the others complete. Throws
/// OutputError when a results.json cannot be written (after the running cases finish).
StudyResults run_study(const Study& study, const StudyRunOptions& options);

/// Statistics of one metric over the Monte-Carlo samples that measured it.
struct MetricStatistics {
  std::string point;               ///< Monte-Carlo around cases or a grid: the point's name; else ""
  std::string name;
  std::size_t n = 0;               ///< samples with a value
  std::optional<double> nominal;   ///< the nominal case's value
  double mean = 0, sd = 0;         ///< sd: sample standard deviation (n - 1)
  double p5 = 0, p50 = 0, p95 = 0; ///< percentiles, linear between order statistics
  double min = 0, max = 0;
};
/// For every metric (pass flags included: their mean is the share passing), over the
/// cases of role Sample in index order; for Monte-Carlo around cases or a grid point
/// (kind "monte_carlo x ..."), for each point in turn. Empty for a study without samples.
std::vector<MetricStatistics> study_statistics(const StudyResults& results);

/// True for a Monte-Carlo study, alone ("monte_carlo") or around cases or a grid.
bool monte_carlo(const std::string& kind);

/// Percentile q in [0, 1] of sorted values, linear interpolation between order statistics
/// (position q (n - 1), as NumPy's default).
double percentile(const std::vector<double>& sorted, double q);

/// A column of summary.csv for one input key. `numeric` when every case that sets the key
/// sets a number (a quantity in units of one kind, or a plain number): the column is then
/// named with the unit ("steering.rate_deg_per_s"; a coefficient in the file's scale
/// "coefficients.NRDOT_x1e-05") and holds the values in `unit`. Otherwise the values are
/// text, as written ("diesel", true), under the bare key.
struct InputColumn {
  std::string key;          ///< the ship-file key
  std::string name;         ///< the column name
  bool numeric = false;
  std::string unit;         ///< the unit of a quantity column (the first case's); "" otherwise
  double scale = 1;         ///< coefficients: the file's coefficient_scale (the value x scale is the coefficient)
};
InputColumn input_column(const StudyResults& results, const std::string& key);
/// The value of `input` in the column's unit; empty when the column is not numeric.
std::optional<double> input_number(const StudyInput& input, const InputColumn& column);
/// "deg/s" -> "deg_per_s", "kn" -> "kn", "%" -> "percent": a unit as part of a name.
std::string unit_suffix(std::string_view unit);

/// summary.csv: one row per case (index, name, role, status, message, every varied input,
/// every metric); numbers in shortest round-trip form, empty when not measured; input
/// columns as `input_column` says.
std::string summary_csv(const StudyResults& results);
/// statistics.csv: one row per metric (Monte-Carlo only).
std::string statistics_csv(const StudyResults& results);
/// report.txt: what was studied, the key parameters per case, failed cases and why, and
/// for Monte-Carlo the statistics and the IMO pass shares.
std::string study_report(const StudyResults& results);

/// study.json: everything of StudyResults except the predictions (docs/study.md).
nlohmann::ordered_json study_json(const StudyResults& results);
/// Reads study.json back. Throws InputError naming `source` when it is not one.
StudyResults study_results_from_json(const nlohmann::ordered_json& json, const std::string& source);

/// Reads the study.json of the shard directory `dir` (the output of `shipman study
/// --shard`) as untrusted input (docs/bad-input.md, "Shards and merge"): study.json and
/// every results.json it names must be regular files inside `dir` once every symlink is
/// resolved, study.json at most 1 GiB and nested at most 64 deep; then as
/// parse_study_json. Throws InputError naming the file, the case and what is wrong.
StudyResults read_study_shard(const std::filesystem::path& dir);
/// study.json's text, checked: its nesting depth, then study_results_from_json, which
/// bounds every count and string, refuses case indices the study does not have (not a
/// whole number, >= total_cases, not of the shard), names and roles that are not those of
/// the study's case of that index (as far as study.json shows: a Monte-Carlo study's
/// nominal case and samples), and a results_file other than where `shipman study` writes
/// the case. Throws InputError naming `source`.
StudyResults parse_study_json(const std::string& text, const std::string& source);
/// Throws OutputError when the merge's output directory `out` is one of the shard
/// directories `dirs`, lies inside one (N11) or holds one, symlinks resolved: OUT is
/// replaced whole.
void check_merge_output(const std::vector<std::string>& dirs, const std::filesystem::path& out);

/// Combines the results of shards of one study. Throws InputError when they are of
/// different studies (fingerprints, kinds or sample counts differ), a case appears twice,
/// two cases have one name, the cases of a Monte-Carlo point have different point names,
/// or cases are missing.
StudyResults merge_study_results(const std::vector<std::pair<std::string, StudyResults>>& shards);

/// Writes study.json, and when the results are complete summary.csv, report.txt and (for
/// Monte-Carlo) statistics.csv into `dir` (created if needed), each atomically. Returns the
/// files written. Throws OutputError.
std::vector<std::filesystem::path> write_study_summary(const StudyResults& results,
                                                       const std::filesystem::path& dir);

/// The samples of a results.json history (history_json: t_s, rudder_deg, advance_m,
/// transfer_m, speed_kn, heading_deg, yaw_rate_deg_s, drift_deg) as a Trajectory: u and v
/// from the speed and drift; the rates of the pose (psi, x0, y0) from the kinematics
/// (pose_rates), those of u, v and r by three-point differences, since the file has none.
Trajectory trajectory_from_history(const nlohmann::ordered_json& history);

/// What the overlay plots (write_study_plots) need of one case, read back from its
/// results.json: the ship's title, length and beam (`display` for the units), the turning
/// circles and zig-zags with their histories and measures, the spiral's points and the
/// X fit's rows; nothing else of the Prediction is filled. `missing_histories` when a
/// turning circle or zig-zag had no history (the study's [output] histories = false):
/// those are left out. Throws InputError naming `source` when it is not a results.json.
struct CaseOverlay {
  std::shared_ptr<const Prediction> prediction;
  bool missing_histories = false;
};
CaseOverlay case_overlay_from_results_json(const nlohmann::ordered_json& results, DisplayUnits display,
                                           const std::string& source);

/// For a study of at most `overlay_limit` cases, reads the results.json of every case
/// that wrote one (`dir` / results_file) into CaseResult::prediction (as
/// case_overlay_from_results_json), so that write_study_plots draws the overlays of a
/// merge as those of a single run. Returns how many cases had no histories (their
/// turning circles and zig-zags cannot be drawn). Throws InputError when a file cannot
/// be read, or lies outside `dir` (docs/bad-input.md, "Shards and merge"), or when the
/// files read would pass `*budget` bytes (when given; decreased by each file's size).
std::size_t read_case_overlays(StudyResults& results, const std::filesystem::path& dir,
                               std::uintmax_t* budget = nullptr);
/// "" for 0, else which overlays are not drawn for `cases` cases without histories, and why.
std::string missing_histories_note(std::size_t cases);

// write_study_plots(): shipman/study/study_plots.hpp (the plots library).

}  // namespace shipman
