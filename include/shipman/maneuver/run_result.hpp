#pragma once
/// How a simulation ended: its status, its outcome and, for a divergence, its diagnosis.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "shipman/core/enum_names.hpp"
#include "shipman/model/force_terms.hpp"

namespace shipman {

/// Why a run stopped. `Diverged` is a numerical failure: see RunResult::message.
enum class RunStatus { EventReached, TimeLimit, ConditionMet, Diverged };

/// How a maneuver ended. Decided once, by the maneuver that ran (run_until gives the
/// default from the status; a maneuver planned to end on its duration calls
/// complete_on_time_limit), and read by every writer: results.json's run.status, the
/// reports, studies.
enum class Outcome {
  Completed,    ///< reached its event or steady state, or ran its planned duration
  TimeLimited,  ///< a run meant to end on an event (a turn's heading change) ran out of time
  Failed,       ///< the simulation diverged: RunResult::message says when, where and why
};

/// The names of Outcome in results.json's run.status (name_of).
template <>
struct EnumNames<Outcome> {
  static constexpr std::array<EnumName<Outcome>, 3> table{
      {{Outcome::Completed, "completed"}, {Outcome::TimeLimited, "time_limit"}, {Outcome::Failed, "failed"}}};
};
/// name_of(outcome), as a C string.
const char* outcome_name(Outcome outcome);

/// Why a run diverged, without its time or state: runs that diverge alike share it
/// (docs/model.md section 5.4).
struct DivergenceCause {
  std::string what;     ///< "the state became non-finite (the motion blew up)", "the drift angle exceeded 45 deg" ...
  char equation = 'N';  ///< the force or moment that drove it: 'X', 'Y' or 'N'
  NondimState at;       ///< where its terms were evaluated
  bool over_grid = false;  ///< `at` is the least plausible state of force_plausibility, not the run's
  std::vector<ForceTerm> terms;  ///< the terms that dominate `equation` at `at` (dominant_terms)
  std::string likely;   ///< the likely cause in words
  /// Same failure, same force, same dominant coefficients.
  bool same_as(const DivergenceCause& o) const;
};

struct RunResult {
  RunStatus status = RunStatus::TimeLimit;
  double t = 0;         ///< time at which the run stopped [s]
  std::string message;  ///< for Diverged: time, state, dominant terms, likely cause
  std::optional<DivergenceCause> cause = std::nullopt;  ///< for Diverged
  Outcome outcome = Outcome::TimeLimited;
  bool ok() const { return outcome != Outcome::Failed; }
  /// For a maneuver that ends on its duration (zig-zag, spiral, pull-out, reverse
  /// spiral): running out of time is completion.
  void complete_on_time_limit() {
    if (outcome == Outcome::TimeLimited) outcome = Outcome::Completed;
  }
};

}  // namespace shipman
