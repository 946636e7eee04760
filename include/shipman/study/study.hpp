#pragma once
/// Studies: many predictions of one base ship, each case changing some inputs
/// (docs/study.md). A study file (TOML) names a base ship file, the maneuvers, and the
/// variations: named cases, a grid, or a Monte-Carlo sample. Inputs are named by the keys
/// of the ship file (docs/ship-file.md), so every value a case sets is validated by the
/// ship-file loader itself; `options.*` keys set the prediction options of the CLI.
///
/// Loading builds every case (its ship data, maneuvers and options) before anything
/// runs, so a bad study file fails at once with every problem listed.

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "shipman/core/enum_names.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/prediction.hpp"

namespace shipman {

/// One input a case changes, as it is written in the ship file's terms.
struct StudyInput {
  std::string key;              ///< ship-file key, e.g. "coefficients.NRDOT", "options.step_s"
  std::string text;             ///< the value as TOML text ("92.7", "\"diesel\"", "12 kn")
  std::optional<double> value;  ///< the number, in the key's unit (file scale for coefficients)
  std::string unit;             ///< the unit of `value` for quantities ("kn"), else ""
};

/// What produced a case.
enum class CaseRole {
  Named,    ///< a [[case]] (possibly crossed with a grid point)
  Grid,     ///< a point of [[grid]] without named cases
  Nominal,  ///< Monte-Carlo: every sampled input at its mean (index 0)
  Sample,   ///< Monte-Carlo: one random sample (indices 1..count)
  Base,     ///< no variations: the base ship as it is
};
/// The names of CaseRole in study.json, the summary CSV and the shard files (name_of, parse_name).
template <>
struct EnumNames<CaseRole> {
  static constexpr std::array<EnumName<CaseRole>, 5> table{{{CaseRole::Named, "case"},
                                                            {CaseRole::Grid, "grid"},
                                                            {CaseRole::Nominal, "nominal"},
                                                            {CaseRole::Sample, "sample"},
                                                            {CaseRole::Base, "base"}}};
};
/// name_of(role), as a C string.
const char* case_role_name(CaseRole role);

/// One prediction of the study.
struct StudyCase {
  std::size_t index = 0;   ///< 0-based; shards run index % N == I
  std::string name;        ///< unique within the study
  CaseRole role = CaseRole::Base;
  std::vector<StudyInput> inputs;  ///< what differs from the base file, in order applied
  ShipData ship;           ///< as the loader read it, overrides applied
  PredictionSpec spec;     ///< maneuvers
  PredictionOptions options;
  std::vector<std::string> warnings;  ///< loader warnings not already given for the base
  /// Non-empty: this case's inputs were rejected by the ship-file loader (only Monte-Carlo
  /// samples can be: a named case or grid point with bad values makes the study invalid).
  /// The case is reported with status "invalid" and this message.
  std::string invalid;
};

/// What a study writes besides the summary (docs/study.md, [output]).
struct StudyOutputSettings {
  bool histories = true;             ///< time histories in each case's results.json
  std::vector<std::string> plots{"svg", "png", "pdf"};  ///< plot formats; empty: none
  std::vector<std::string> histograms;    ///< Monte-Carlo: metrics to draw histograms of
  std::size_t overlay_limit = 24;    ///< overlay plots only for studies with at most this many cases
};

/// A loaded, validated study.
struct Study {
  std::string file;           ///< the study file as given (messages, report)
  std::string title;
  std::string description;
  std::string base_file;      ///< as written in the study file (relative to it)
  std::filesystem::path base_path;  ///< resolved
  std::string ship_title;     ///< the base ship's title
  DisplayUnits display;       ///< the base ship's report units
  double length = 0;          ///< the base ship's L [m]
  double approach_speed = 0;  ///< the base ship's u0 [m/s]
  /// The base file's model.coefficient_scale: coefficient inputs are numbers in it.
  double coefficient_scale = 1;
  std::string kind;           ///< "base", "cases", "grid", "cases x grid", "monte_carlo", "monte_carlo x grid" ...
  std::optional<std::uint64_t> seed;  ///< Monte-Carlo
  std::size_t sample_count = 0;       ///< Monte-Carlo samples (cases = samples + 1 nominal)
  std::vector<std::string> sampling;  ///< Monte-Carlo: one line per sampled input, for the report
  StudyOutputSettings output;
  std::vector<StudyCase> cases;
  std::vector<std::string> warnings;  ///< the base ship file's loader warnings
  /// Hex digest of the study file and the base ship file (FNV-1a 64): shards of the same
  /// study have the same fingerprint, which `merge_study_results` checks.
  std::string fingerprint;
  std::string file_sha256;       ///< SHA-256 of the study file's bytes
  std::string base_sha256;       ///< SHA-256 of the base ship file's bytes
};

/// What the loader reports while it builds the cases, which can take minutes for a large
/// Monte-Carlo (docs/study.md section 9).
struct StudyLoadObserver {
  /// Called once, when the first case is built and valid, with the study so far (its
  /// settings and that case) and the number of cases it will have: the bounds can be
  /// checked from it before the others are built. May throw (InputError) to refuse.
  std::function<void(const Study& so_far, std::size_t total_cases)> first_case;
  /// Called after each case is built: how many are, of how many.
  std::function<void(std::size_t built, std::size_t total_cases)> progress;
};

/// Reads and validates a study file and builds every case. Throws InputError listing every
/// problem (file, line, key, message, nearest known key for a misspelt one); nothing runs.
Study load_study_file(const std::filesystem::path& path, const StudyLoadObserver& observer = {});

/// The same from text; `name` is used in messages, relative paths (the base ship file)
/// are resolved against `directory`.
Study parse_study(std::string_view text, const std::string& name, const std::filesystem::path& directory,
                  const StudyLoadObserver& observer = {});

/// The random number stream of Monte-Carlo case `index` under `seed`: std::mt19937_64
/// (whose output the C++ standard fixes) seeded with splitmix64(seed + splitmix64(index)),
/// so a case draws the same numbers however cases are spread over threads and shards.
/// Uniforms take the top 53 bits; normal deviates come from the Box-Muller transform
/// written out here (std::normal_distribution is not the same across standard libraries).
class StudyRandom {
 public:
  StudyRandom(std::uint64_t seed, std::uint64_t index);
  double uniform();  ///< [0, 1)
  double normal();   ///< standard normal, one Box-Muller pair per call (cosine branch)

 private:
  std::mt19937_64 engine_;
};

}  // namespace shipman
