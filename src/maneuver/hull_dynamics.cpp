// The 3-DOF manoeuvring model on the simulator: the hull model's rates (docs/model.md
// section 4, docs/mmg.md section 3) and the checks of a failing run (docs/model.md section 5.4).
#include "shipman/maneuver/dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "shipman/core/units.hpp"

namespace shipman {

namespace {

/// A number as a reader wants it: fixed to `decimals` when of ordinary size, else 4 digits
/// with an exponent (never the 300 digits of a blown-up heading).
std::string readable(double x, int decimals) {
  if (std::isfinite(x) && std::abs(x) < 1e6) return fmt::format("{:.{}f}", x, decimals);
  return fmt::format("{:.4g}", x);
}

}  // namespace

std::optional<RunResult> HullDynamics::check(const Instant<Vector>& from, const Instant<Vector>& to) const {
  // The step of every run: the bounds below all hold (tested as they are below, in one
  // expression, before any state is copied or any text is made).
  const Vector& y = to.x;
  if (std::all_of(y.begin(), y.end(), [](double c) { return std::isfinite(c); }) && y[kU] > 0 &&
      !(y[kU] > 2 * model_.approach_speed()) && !(std::abs(y[kR]) * model_.length() > 2 * y[kU]) &&
      !(std::abs(y[kV]) > y[kU]))
    return std::nullopt;
  const State x = State::from(to.x), x_ = State::from(from.x);
  const double t = to.t, t_ = from.t;
  auto describe_state = [&](const State& s, double rudder) {
    return fmt::format("u = {:.4g} m/s, v = {:.4g} m/s, r = {:.4g} deg/s, heading {} deg, rudder {} deg", s.u, s.v,
                       units::deg(s.r), readable(units::deg(s.psi), 1), readable(units::deg(rudder), 2));
  };
  auto nondim = [&](const State& s, double rudder) {
    const double L = model_.length();
    return NondimState{(s.u - model_.approach_speed()) / s.u, s.v / s.u, s.r * L / s.u, rudder};
  };
  // The likely cause in the words of the ship's model: Abkowitz coefficients or MMG parameters.
  const DivergenceHints& hints = model_.visit([](const auto& m) -> const DivergenceHints& { return m.divergence_hints(); });
  DivergenceCause cause;
  std::string when;
  std::string bound;  // what the bound means
  const State* where = &x;
  double where_rudder = to.rudder;
  if (!x.finite()) {
    cause.what = "the state became non-finite (the motion blew up)";
    when = fmt::format("between t = {} s and {} s (last finite state: {})", readable(t_, 1), readable(t, 1),
                       describe_state(x_, from.rudder));
    cause.likely = hints.blown_up;
    where = &x_;
    where_rudder = from.rudder;
    cause.equation = 0;
  } else if (!(x.u > 0)) {
    cause.what = "the forward speed fell to zero or below";
    bound = "the model is expanded about forward motion and means nothing there";
    cause.likely = hints.stalled;
    cause.equation = 'X';
    where = &x_;
    where_rudder = from.rudder;
  } else if (x.u > 2 * model_.approach_speed()) {
    cause.what = "the forward speed grew past twice the approach speed";
    cause.likely = hints.overspeed;
    cause.equation = 'X';
  } else if (std::abs(x.r) * model_.length() > 2 * x.u) {
    cause.what = "the turning radius fell below half the ship length";
    bound = "|r L/u| > 2 is far outside the captive-model tests";
    cause.likely = hints.tight_turn;
    cause.equation = 'N';
  } else if (std::abs(x.v) > x.u) {
    cause.what = "the drift angle exceeded 45 deg";
    bound = "|v/u| > 1 is far outside the range of the captive-model tests";
    cause.likely = hints.drift;
    cause.equation = 'Y';
  } else {
    return std::nullopt;
  }
  if (when.empty()) when = fmt::format("at t = {} s ({})", readable(t, 1), describe_state(x, to.rudder));
  cause.at = nondim(*where, where_rudder);
  if (cause.equation == 0) {
    // Blown up within a step: the state it came from may not show the culprit (v = 0 hides
    // NVVV v^3). When the forces are implausible somewhere near, that is the place.
    const ForcePlausibility p = force_plausibility(model_, max_rudder_);
    if (!p.plausible) {
      cause.at = p.at;
      cause.over_grid = true;
      cause.equation = p.equation;
    } else {
      const char e = model_.visit([&](const auto& m) { return m.driving_force(cause.at); });
      cause.equation = e ? e : p.equation;
    }
  }
  cause.terms = model_.visit([&](const auto& m) { return m.dominant_terms(cause.equation, cause.at); });
  std::string terms;
  for (const ForceTerm& term : cause.terms)
    terms += fmt::format("{}{} {} = {:.4g}", terms.empty() ? "" : ", ", monomial_name(term.monomial),
                         monomial_text(term.monomial), term.value);
  std::string message = cause.what + " " + when;
  if (!bound.empty()) message += "; " + bound;
  if (!terms.empty())
    message += fmt::format("; {} {} is dominated by {}", equation_name(cause.equation),
                           cause.over_grid ? "at " + describe(cause.at) : "there", terms);
  message += "; likely cause: " + cause.likely;
  RunResult r{RunStatus::Diverged, t, message};
  r.cause = std::move(cause);
  return r;
}

}  // namespace shipman
