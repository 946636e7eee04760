// shipman: command-line front end. Parses arguments, calls the library, maps errors to
// messages and exit codes (in one place: run). Holds no physics. Each subcommand is its
// own files: predict_command (and imo_command), check_command, study_command.

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <utility>

#include "check_command.hpp"
#include "did_you_mean.hpp"
#include "exit_codes.hpp"
#include "predict_command.hpp"
#include "shipman/core/errors.hpp"
#include "heap_tuning.hpp"
#include "shipman/core/provenance.hpp"
#include "standard_output.hpp"
#include "study_command.hpp"

static int run(int argc, char** argv);

int main(int argc, char** argv) { return shipman::cli::finish_standard_output(run(argc, argv)); }

static int run(int argc, char** argv) {
  using namespace shipman::cli;
  shipman::back_heap_with_huge_pages();  // a short run spends less in page faults (bench/README.md)
  CLI::App app{"shipman - prediction of the standard maneuvers of surface ships\n"
               "(turning circle, zig-zag, spiral, pull-out, crash stop) from the nonlinear\n"
               "Abkowitz model or the MMG model, and the IMO criteria (MSC.137(76));\n"
               "the successor of DTMB program XPMC (Strom-Tejsen, 1965)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "shipman " + std::string(shipman::shipman_version()));
  shipman::record_command_line(shipman::command_line_of(argc, argv));

  PredictArgs predict_args, imo_args;
  CLI::App* predict_cmd = add_predict_command(app, predict_args);
  CLI::App* imo_cmd = add_imo_command(app, imo_args);
  std::string check_file;
  CLI::App* check_cmd = add_check_command(app, check_file);
  const StudyCommands study_commands(app);  // `study` and `merge` (docs/study.md)

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    if (code != 0) std::cerr << usage_suggestions(app, argc, argv);
    return code == 0 ? kOk : kUsage;
  }
  // An option the run would ignore is a usage error, never a silent choice.
  for (auto [cmd, args] : {std::pair{predict_cmd, &predict_args}, std::pair{imo_cmd, &imo_args}}) {
    if (!cmd->parsed()) continue;
    if (const std::string why = ignored_options(*cmd, *args); !why.empty()) {
      std::cerr << why << "\nRun with --help for more information.\n";
      return kUsage;
    }
  }
  try {
    if (predict_cmd->parsed()) return run_predict(predict_args);
    if (check_cmd->parsed()) return run_check(check_file);
    if (imo_cmd->parsed()) return run_predict(imo_args);
    if (const auto code = study_commands.run()) return *code;
  } catch (const shipman::InputError& e) {
    std::cerr << "shipman: bad input:\n" << e.what() << "\n";
    return kInputError;
  } catch (const shipman::OutputError& e) {
    std::cerr << "shipman: " << e.what() << "\n";
    return kOutputError;
  } catch (const std::exception& e) {
    std::cerr << "shipman: internal error (please report): " << e.what() << "\n";
    return kInternal;
  }
  return kUsage;
}
