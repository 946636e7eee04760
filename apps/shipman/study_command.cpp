// The `study` and `merge` subcommands: arguments, progress display, and the calls into
// the study library (include/shipman/study/). No physics here.

#include "study_command.hpp"
#include "standard_output.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <cstdio>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <unistd.h>

#include "shipman/core/errors.hpp"
#include "shipman/core/output_directory.hpp"
#include "shipman/study/results.hpp"
#include "shipman/study/study.hpp"
#include "shipman/study/study_plots.hpp"
#include "shipman/study/study_work.hpp"
#include "shipman/work_estimate.hpp"

namespace shipman::cli {

double memory_limit_bytes() {
  const char* text = std::getenv("SHIPMAN_MEMORY_LIMIT_GB");
  if (!text || !*text) return PredictionOptions{}.memory_limit_bytes;
  char* end = nullptr;
  const double gb = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(gb) || !(gb > 0) || gb > 1e6)
    throw InputError({{"", 0, "SHIPMAN_MEMORY_LIMIT_GB",
                       fmt::format("expected a number of gigabytes above 0 and at most 1e6, found \"{}\"", text)}});
  return gb * 1e9;
}

std::optional<double> free_bytes(const std::string& dir) {
  std::error_code ec;
  std::filesystem::path probe = std::filesystem::absolute(dir, ec);
  while (!ec && probe.has_relative_path() && !std::filesystem::exists(probe, ec)) probe = probe.parent_path();
  const auto space = std::filesystem::space(probe, ec);
  if (ec) return std::nullopt;
  return static_cast<double>(space.available);
}

namespace {

constexpr int kOk = 0;
constexpr int kCaseFailed = 4;  // as `predict` when a maneuver failed

/// "I/N" -> (I, N), 0 <= I < N.
std::pair<unsigned, unsigned> parse_shard(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return InputError({{"", 0, "--shard", fmt::format("expected I/N with 0 <= I < N, e.g. 0/4; found \"{}\" ({})", text, why)}});
  };
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw bad("no /");
  try {
    std::size_t used = 0;
    const long i = std::stol(text.substr(0, slash), &used);
    if (used != slash) throw bad("I is not a whole number");
    const std::string rest = text.substr(slash + 1);
    const long n = std::stol(rest, &used);
    if (used != rest.size()) throw bad("N is not a whole number");
    if (n < 1 || n > 100000) throw bad("N must be 1 to 100000");
    if (i < 0 || i >= n) throw bad("I must be 0 to N-1");
    return {static_cast<unsigned>(i), static_cast<unsigned>(n)};
  } catch (const std::invalid_argument&) {
    throw bad("not a number");
  } catch (const std::out_of_range&) {
    throw bad("number out of range");
  }
}

std::vector<std::string> split_formats(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) out.push_back(part);
  return out;
}

/// Progress on standard error: a redrawn bar on a terminal, plain lines otherwise (at
/// every 10 % and at most every 10 s), nothing with --progress none.
class ProgressDisplay {
 public:
  ProgressDisplay(const std::string& mode, bool quiet) {
    if (quiet || mode == "none") mode_ = Mode::None;
    else if (mode == "bar") mode_ = Mode::Bar;
    else if (mode == "lines") mode_ = Mode::Lines;
    else mode_ = isatty(fileno(stderr)) ? Mode::Bar : Mode::Lines;
  }
  /// The validation's progress: shown only once it has taken 2 s, so that a small study
  /// prints nothing.
  void validating(std::size_t built, std::size_t total, double elapsed) {
    if (mode_ == Mode::None || total == 0 || elapsed < 2) return;
    const double left = built ? elapsed / static_cast<double>(built) * static_cast<double>(total - built) : 0;
    if (mode_ == Mode::Bar) {
      std::fprintf(stderr, "\rshipman: study: validating %zu/%zu cases, %.1f s, about %.0f s left   ", built, total,
                   elapsed, left);
      if (built == total) std::fprintf(stderr, "\n");
      std::fflush(stderr);
      return;
    }
    const std::size_t decile = 10 * built / total;
    if (built == total || decile > last_decile_ || elapsed - last_time_ >= 10) {
      last_decile_ = decile;
      last_time_ = elapsed;
      std::fprintf(stderr, "shipman: study: %zu/%zu cases validated, %.1f s\n", built, total, elapsed);
      std::fflush(stderr);
    }
    if (built == total) last_decile_ = 0, last_time_ = 0;  // the runs' progress starts afresh
  }
  void update(const StudyProgress& p) {
    if (mode_ == Mode::None || p.total == 0) return;
    const double left = p.done ? p.elapsed / static_cast<double>(p.done) * static_cast<double>(p.total - p.done) : 0;
    if (mode_ == Mode::Bar) {
      constexpr int kWidth = 30;
      const int filled = static_cast<int>(kWidth * p.done / p.total);
      std::fprintf(stderr, "\rshipman: study [%s%s] %zu/%zu cases, %zu failed, %.1f s, about %.0f s left   ",
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(kWidth - filled), '.').c_str(), p.done, p.total, p.failed, p.elapsed, left);
      if (p.done == p.total) std::fprintf(stderr, "\n");
      std::fflush(stderr);
      return;
    }
    const std::size_t decile = 10 * p.done / p.total;
    if (p.done == p.total || decile > last_decile_ || p.elapsed - last_time_ >= 10) {
      last_decile_ = decile;
      last_time_ = p.elapsed;
      std::fprintf(stderr, "shipman: study: %zu/%zu cases done, %zu failed, %.1f s\n", p.done, p.total, p.failed, p.elapsed);
      std::fflush(stderr);
    }
  }

 private:
  enum class Mode { None, Bar, Lines } mode_ = Mode::Lines;
  std::size_t last_decile_ = 0;
  double last_time_ = 0;
};

/// Refuses a study that cannot fit in memory (exit 1); warns when its outputs may not fit on
/// the output's disk;
/// warns above 1 GB of either (docs/study.md "Work and memory bounds").
/// With `warn` false only refuses (the warnings were given from the early estimate).
void check_study_work(const StudyWork& w, double memory_limit, const std::string& output_dir, bool warn = true) {
  if (w.memory_bytes > memory_limit)
    throw InputError({{"", 0, "--jobs",
                       fmt::format("the cases running at once could take up to {} of memory (case \"{}\" alone up to "
                                   "{}), above the limit of {}; run fewer --jobs, make the step larger or the maneuvers "
                                   "shorter (or raise the limit, docs/study.md#work-and-memory-bounds)",
                                   byte_text(w.memory_bytes), w.largest_case, byte_text(w.largest_case_memory),
                                   byte_text(memory_limit))}});
  if (!warn) return;
  // An upper bound, and the set is written whole or not at all (docs/faults.md): a warning.
  if (const auto free = free_bytes(output_dir); free && w.output_bytes > *free)
    std::cerr << fmt::format("shipman: warning: {}: the study's outputs ({} cases) could take up to {} and the disk "
                             "has {} free; if it fills, the study fails (exit 3) and {} stays as it was; split it "
                             "into shards (--shard) on other disks, or set [output] histories = false\n",
                             output_dir, w.cases, byte_text(w.output_bytes), byte_text(*free), output_dir);
  if (w.memory_bytes > kWarnMemoryBytes)
    std::cerr << fmt::format("shipman: warning: the cases running at once could take up to {} of memory\n",
                             byte_text(w.memory_bytes));
  if (w.output_bytes > kWarnOutputBytes)
    std::cerr << fmt::format("shipman: warning: the study's outputs in {}/ could take up to {} ({} cases, up to {:.3g} s "
                             "simulated)\n", output_dir, byte_text(w.output_bytes), w.cases, w.simulated_time);
}

void print_plots(const StudyPlots& plots, bool quiet) {
  if (!plots.problem.empty()) std::cerr << "shipman: warning: " << plots.problem << "\n";
  if (!quiet && !plots.written.empty()) std::cerr << fmt::format("shipman: wrote {} plot files to plots/\n", plots.written.size());
}

/// f(), writing into `out`'s staging directory, with the staging path in an OutputError's
/// message replaced by the output directory's, and a note that nothing was replaced.
template <class F>
auto staged(const OutputDirectory& out, F f) -> decltype(f()) {
  try {
    return f();
  } catch (const OutputError& e) {
    throw OutputError(fmt::format("{}\n(nothing was replaced: {} holds what it held before)",
                                  out.name_in_message(e.what()), out.target().string()));
  }
}

int exit_code(const StudyResults& r) {
  for (const auto& c : r.cases)
    if (c.status != "ok") return kCaseFailed;
  return kOk;
}

void print_failures(const StudyResults& r) {
  std::size_t n = 0;
  for (const auto& c : r.cases) n += c.status != "ok";
  if (n) std::cerr << fmt::format("shipman: {} of {} cases failed or were invalid (see report.txt / summary.csv)\n", n, r.cases.size());
}

}  // namespace

StudyCommands::StudyCommands(CLI::App& app) {
  study_ = app.add_subcommand("study", "Run a study: many cases of one ship (named cases, a grid, or Monte-Carlo)");
  study_->footer(
      "The study file (TOML, docs/study.md) names a base ship file, the maneuvers, and the cases:\n"
      "[[case]] tables overriding ship-file keys, [[grid]] axes, or [monte_carlo] with a count, a\n"
      "seed and distributions. Every case is validated before any runs. DIR receives study.json,\n"
      "summary.csv, report.txt, report.html, statistics.csv (Monte-Carlo), plots/ and cases/NNNN_NAME/results.json.\n"
      "Results do not depend on --jobs. With --shard I/N only the cases with index % N == I run and\n"
      "DIR receives study.json and cases/; `shipman merge` then writes the summary.\n"
      "The work is bounded before any case runs, first from the first case before the others are\n"
      "built: memory above SHIPMAN_MEMORY_LIMIT_GB (default 8) is refused; outputs that may not fit\n"
      "on the disk are warned about (docs/study.md section 9). A long validation shows its progress.\n"
      "Exit codes: 0 ok, 1 bad input, 2 bad usage, 3 cannot write output, 4 some case failed.");
  study_->add_option("study", study_file_, "Study file (TOML, docs/study.md)")->required()->check(CLI::ExistingFile);
  study_->add_option("-o,--output", output_dir_,
                     "Output directory (required unless --list); replaced as a whole (new, empty or an earlier "
                     "output set: docs/faults.md)");
  study_->add_option("-j,--jobs", jobs_, "Worker threads (default: the machine's cores)")->check(CLI::Range(1u, 4096u));
  study_->add_option("--shard", shard_, "Run only shard I of N (cases with index % N == I), e.g. 0/4");
  study_->add_option("--plots", plots_, "Plot formats, comma-separated: svg,png,pdf (default: the study's [output] plots, else all three)");
  study_->add_flag("--no-plots", no_plots_, "Do not draw plots");
  study_->add_option("--progress", progress_, "bar, lines or none (default: bar on a terminal, lines otherwise)")
      ->check(CLI::IsMember({"bar", "lines", "none"}));
  study_->add_flag("--list", list_, "Validate the study and list its cases; run nothing, write nothing");
  study_->add_flag("-q,--quiet", quiet_, "No progress and no list of files written");

  merge_ = app.add_subcommand("merge", "Merge the outputs of study shards into one summary");
  merge_->footer(
      "Each DIR is the output of `shipman study ... --shard I/N` (its study.json). The merge checks\n"
      "that they come from the same study and together hold every case once, then writes\n"
      "study.json, summary.csv, report.txt and statistics.csv (Monte-Carlo) to OUT: the same files\n"
      "as a single run, and report.html with its plots: the measures against the inputs, the\n"
      "Monte-Carlo histograms, and the overlays, read from each case's results.json in its shard\n"
      "(turning circles and zig-zags need the study's [output] histories = true; else stderr says\n"
      "they are not drawn). Each case's results.json stays in DIR/cases/ (study.json names it).\n"
      "A shard is untrusted input: the merge reads only regular files inside each DIR (symlinks\n"
      "resolved), of bounded size, and refuses case indices, names and files that are not the\n"
      "study's (docs/bad-input.md, \"Shards and merge\"). OUT must lie outside every DIR.");
  merge_->add_option("dirs", merge_dirs_, "Output directories of the shards")->required()->check(CLI::ExistingDirectory);
  merge_->add_option("-o,--output", merge_output_,
                     "Directory for the merged summary; replaced as a whole (outside every DIR)")->required();
  merge_->add_option("--plots", plots_, "Plot formats, comma-separated: svg,png,pdf (default: all three)");
  merge_->add_flag("--no-plots", no_plots_, "Do not draw plots");
  merge_->add_flag("-q,--quiet", quiet_, "Do not list the files written");
}

std::optional<int> StudyCommands::run() const {
  if (study_->parsed()) return run_study();
  if (merge_->parsed()) return run_merge();
  return std::nullopt;
}

int StudyCommands::run_study() const {
  const auto t0 = std::chrono::steady_clock::now();
  if (output_dir_.empty() && !list_) {
    std::cerr << "shipman study: -o DIR is required (or --list to validate only); see shipman study --help\n";
    return 2;  // bad usage, as CLI11's own errors
  }
  const double memory_limit = memory_limit_bytes();
  StudyRunOptions options;
  options.jobs = jobs_;
  if (!shard_.empty()) std::tie(options.shard_index, options.shard_count) = parse_shard(shard_);
  const bool complete_run = options.shard_count == 1;
  auto plot_formats = [&](const StudyOutputSettings& output) {
    return no_plots_ ? std::vector<std::string>{} : plots_.empty() ? output.plots : split_formats(plots_);
  };
  // The bounds are checked from the first case, before the others are built (a large
  // Monte-Carlo validates for minutes), and the validation shows its progress.
  ProgressDisplay display(progress_, quiet_);
  StudyLoadObserver observer;
  bool checked_early = false;
  if (!list_)
    observer.first_case = [&](const Study& so_far, std::size_t total) {
      StudyRunOptions o = options;
      o.keep_predictions = complete_run && !plot_formats(so_far.output).empty() && total <= so_far.output.overlay_limit;
      check_study_work(estimate_study_work(so_far.cases.front(), total, so_far.output, o), memory_limit, output_dir_);
      checked_early = true;
    };
  observer.progress = [&](std::size_t built, std::size_t total) {
    display.validating(built, total, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  };
  Study study = load_study_file(study_file_, observer);
  for (StudyCase& c : study.cases) c.options.memory_limit_bytes = memory_limit;
  for (const auto& w : study.warnings) std::cerr << "shipman: warning: " << w << "\n";
  if (list_) {
    print(fmt::format("{}: OK: \"{}\", {} case{} ({}), base {}\n", study_file_, study.title, study.cases.size(),
                      study.cases.size() == 1 ? "" : "s", study.kind, study.base_file));
    for (const auto& c : study.cases) {
      if (c.index % options.shard_count != options.shard_index) continue;
      std::string set;
      for (const auto& i : c.inputs) set += (set.empty() ? "" : ", ") + i.key + " = " + i.text;
      print(fmt::format("  {:>4}  {}{}{}\n", c.index, c.name, set.empty() ? "" : ": " + set,
                        c.invalid.empty() ? "" : "  [invalid: " + c.invalid + "]"));
    }
    return kOk;
  }
  const std::vector<std::string> formats = plot_formats(study.output);
  for (const auto& f : formats)
    if (f != "svg" && f != "png" && f != "pdf")
      throw InputError({{"", 0, "--plots", fmt::format("unknown plot format \"{}\"; expected svg, png or pdf", f)}});
  // Every file goes into a staging directory that replaces DIR whole once all are written
  // (docs/faults.md): cases/, the summary and the plots are one set.
  OutputDirectory out(output_dir_, "study");
  options.output_dir = out.staging();
  options.keep_predictions = complete_run && !formats.empty() && study.cases.size() <= study.output.overlay_limit;
  check_study_work(estimate_study_work(study, options), memory_limit, output_dir_, !checked_early);
  options.progress = [&](const StudyProgress& p) { display.update(p); };
  std::vector<std::filesystem::path> written;
  std::optional<StudyPlots> plots;
  const StudyResults results = staged(out, [&] {
    StudyResults r = shipman::run_study(study, options);
    written = write_study_summary(r, out.staging());
    if (complete_run) plots = write_study_plots(r, out.staging(), formats);
    return r;
  });
  out.commit();
  if (plots) {
    plots->problem = out.name_in_message(plots->problem);
    print_plots(*plots, quiet_);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!quiet_) {
    std::cerr << fmt::format("shipman: {} case{} in {:.1f} s ({:.1f} cases/s); wrote", results.cases.size(),
                             results.cases.size() == 1 ? "" : "s", seconds, static_cast<double>(results.cases.size()) / seconds);
    for (const auto& f : written) std::cerr << " " << f.filename().string();
    std::cerr << fmt::format(" and cases/ to {}/\n", output_dir_);
    if (!complete_run)
      std::cerr << fmt::format("shipman: shard {}/{}: run the other shards, then `shipman merge DIR... -o OUT`\n",
                               options.shard_index, options.shard_count);
  }
  print_failures(results);
  return exit_code(results);
}

int StudyCommands::run_merge() const {
  const std::vector<std::string> formats = no_plots_ ? std::vector<std::string>{}
                                           : plots_.empty() ? std::vector<std::string>{"svg", "png", "pdf"}
                                                            : split_formats(plots_);
  // OUT is replaced whole: never a shard directory, inside one (N11) or holding one.
  check_merge_output(merge_dirs_, merge_output_);
  std::vector<std::pair<std::string, StudyResults>> shards;
  std::size_t without_histories = 0;  // said once, for all the shards
  // The overlays keep what they read of the cases' results.json: half the memory limit.
  std::uintmax_t overlay_bytes = static_cast<std::uintmax_t>(memory_limit_bytes() / 2);
  for (const auto& dir : merge_dirs_) {
    // A shard is untrusted input: only files inside DIR, bounded (docs/bad-input.md).
    StudyResults shard = read_study_shard(dir);
    const std::string path = (std::filesystem::path(dir) / "study.json").string();
    // The overlays are drawn from each case's results.json, as a single run draws them.
    if (!formats.empty()) without_histories += read_case_overlays(shard, dir, &overlay_bytes);
    // Each case's results.json stays in its shard: name it relative to the merged output.
    std::error_code ec;
    const auto to_shard = std::filesystem::proximate(std::filesystem::absolute(dir), std::filesystem::absolute(merge_output_), ec);
    if (!ec)
      for (auto& c : shard.cases)
        if (!c.results_file.empty()) c.results_file = (to_shard / c.results_file).lexically_normal().string();
    shards.emplace_back(path, std::move(shard));
  }
  const StudyResults merged = merge_study_results(shards);
  OutputDirectory out(merge_output_, "merge");  // one set, replacing OUT whole (docs/faults.md)
  std::vector<std::filesystem::path> written;
  StudyPlots plots = staged(out, [&] {
    written = write_study_summary(merged, out.staging());
    return write_study_plots(merged, out.staging(), formats);
  });
  out.commit();
  plots.problem = out.name_in_message(plots.problem);
  if (without_histories) std::cerr << "shipman: warning: " << missing_histories_note(without_histories) << "\n";
  print_plots(plots, quiet_);
  if (!quiet_) {
    std::cerr << fmt::format("shipman: merged {} cases from {} director{} into", merged.cases.size(), shards.size(),
                             shards.size() == 1 ? "y" : "ies");
    for (const auto& f : written) std::cerr << " " << f.filename().string();
    std::cerr << fmt::format(" in {}/\n", merge_output_);
  }
  print_failures(merged);
  return exit_code(merged);
}

}  // namespace shipman::cli
