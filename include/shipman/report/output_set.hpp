#pragma once
/// A prediction's output set, as `shipman predict -o DIR` writes it (docs/results.md):
/// report.txt, results.json and one CSV history per maneuver run. The plots and
/// report.html are added by shipman/report/prediction_outputs.hpp (the plots library).

#include <filesystem>
#include <string>
#include <vector>

#include "shipman/core/atomic_file.hpp"
#include "shipman/prediction/results.hpp"

namespace shipman {

/// One file of the set: its name in the output directory and its content.
struct NamedOutput {
  std::string name;  ///< "report.txt", "results.json", "turning_+35.0.csv", "zigzag_20_20_starboard.csv" ...
  PiecewiseContent content;
};

/// The text files of `p`, in the order written: report.txt, results.json, then the
/// histories (turning circles, zig-zags, spiral, pull-outs, reverse spiral). Two
/// maneuvers with the same name (the same zig-zag twice) get _2, _3, ... The contents
/// refer to `p`, which must outlive them.
std::vector<NamedOutput> prediction_text_outputs(const Prediction& p);

/// Writes prediction_text_outputs(p) into `dir` (created if missing) as one set: every
/// file replaces its predecessor or none does. An interrupt while the files are written
/// stops the program at once and replaces nothing (hidden temporaries ".NAME.tmp-XXXXXX"
/// may stay: in an output set's staging directory, which the next run removes); one during
/// the renames, which take milliseconds, takes effect after the last (DeferredSignals).
/// Returns the paths written, in order. Throws
/// OutputError naming the path and the reason.
std::vector<std::filesystem::path> write_text_outputs(const Prediction& p, const std::filesystem::path& dir);

}  // namespace shipman
