// The IMO criteria and their limits (docs/imo.md section 1).
#include "shipman/analysis/imo.hpp"

#include <algorithm>
#include <fmt/format.h>

namespace shipman::imo {

double first_overshoot_limit_10_10(double l_over_v) {
  if (l_over_v < 10) return 10.0;
  if (l_over_v >= 30) return 20.0;
  return 5.0 + 0.5 * l_over_v;
}

double second_overshoot_limit_10_10(double l_over_v) {
  if (l_over_v < 10) return 25.0;
  if (l_over_v >= 30) return 40.0;
  return 17.5 + 0.75 * l_over_v;
}

const char* verdict_name(Verdict v) { return name_of(v).data(); }  // a literal: NUL-terminated

std::size_t Assessment::within_scope() const {
  return static_cast<std::size_t>(std::count_if(criteria.begin(), criteria.end(), [](const Criterion& c) { return c.within_scope; }));
}

std::size_t Assessment::assessed() const {
  return static_cast<std::size_t>(std::count_if(criteria.begin(), criteria.end(), [](const Criterion& c) { return c.assessed(); }));
}

std::size_t Assessment::failed() const {
  return static_cast<std::size_t>(
      std::count_if(criteria.begin(), criteria.end(), [](const Criterion& c) { return c.assessed() && !c.passes(); }));
}

Verdict Assessment::verdict() const {
  if (failed() > 0) return Verdict::Fails;
  const bool all = std::all_of(criteria.begin(), criteria.end(),
                               [](const Criterion& c) { return !c.within_scope || c.assessed(); });
  // No criteria at all is no assessment, not a pass.
  return all && assessed() > 0 ? Verdict::Passes : Verdict::Incomplete;
}

bool Assessment::passes() const { return verdict() == Verdict::Passes; }

std::string Assessment::summary() const {
  std::string outside;
  for (const Criterion& c : criteria)
    if (!c.within_scope) outside += fmt::format("{}{}", outside.empty() ? "" : ", ", c.reference);
  const std::size_t scope = within_scope(), done = assessed(), failing = failed();
  std::size_t missing = 0;
  for (const Criterion& c : criteria) missing += c.within_scope && !c.assessed();
  const std::string tail = outside.empty() ? "" : fmt::format("; outside the model's scope, not assessed: {}", outside);
  switch (verdict()) {
    case Verdict::Passes:
      return fmt::format("meets all {} criteria within the model's scope{}", scope, tail);
    case Verdict::Fails:
      return fmt::format("fails {} of {} assessed criteria{}{}", failing, done,
                         missing ? fmt::format(" ({} more within the model's scope not assessed)", missing) : "", tail);
    case Verdict::Incomplete: break;
  }
  return fmt::format("no verdict: {} of {} criteria within the model's scope not assessed ({}; see the notes){}",
                     missing, scope, done ? fmt::format("the {} assessed pass", done) : std::string("none was assessed"),
                     tail);
}

}  // namespace shipman::imo
