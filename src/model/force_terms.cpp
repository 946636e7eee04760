// The forces term by term and their plausibility, for the divergence diagnosis
// (docs/model.md section 5.4).
#include "shipman/model/force_terms.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "shipman/core/units.hpp"

namespace shipman {
char largest_force(const Coefficients& c, const NondimState& x) {
  // Each force over its own mass term, so that the coupling of the mass matrix does not
  // blame the sway force for a yaw moment.
  char best = 'N';
  double best_size = -1;
  for (const auto& [e, mass] : {std::pair{'X', Coef::XUDOT}, {'Y', Coef::YVDOT}, {'N', Coef::NRDOT}}) {
    double f = 0;
    for (const ForceTerm& t : force_terms(c, e, x)) f += t.value;
    const double size = std::isnan(f) ? INFINITY : std::abs(f / c[mass]);
    if (size > best_size) {
      best_size = size;
      best = e;
    }
  }
  return best;
}

double term_monomial(const Monomial& m, const NondimState& x) { return monomial_value(m, x.du, x.v, x.r, x.delta); }

std::vector<ForceTerm> force_terms(const Coefficients& c, char equation, const NondimState& x) {
  std::vector<ForceTerm> terms;
  for (const Term& t : c.terms()) {
    if (t.monomial.equation != equation || t.monomial.is_mass_term()) continue;
    terms.push_back({t.monomial, t.value * term_monomial(t.monomial, x)});
  }
  // Largest first; a NaN term (inf * 0) sorts first too: it is what broke the force.
  std::stable_sort(terms.begin(), terms.end(), [](const ForceTerm& a, const ForceTerm& b) {
    const double ma = std::isnan(a.value) ? INFINITY : std::abs(a.value);
    const double mb = std::isnan(b.value) ? INFINITY : std::abs(b.value);
    return ma > mb;
  });
  return terms;
}

std::vector<ForceTerm> dominant_terms(const Coefficients& c, char equation, const NondimState& x) {
  std::vector<ForceTerm> all = force_terms(c, equation, x);
  std::vector<ForceTerm> out;
  if (all.empty() || all.front().value == 0) return out;
  const double top = std::isfinite(all.front().value) ? std::abs(all.front().value) : INFINITY;
  for (const ForceTerm& t : all) {
    if (out.size() == 3) break;
    const double m = std::isnan(t.value) ? INFINITY : std::abs(t.value);
    if (!out.empty() && !(m * 10 >= top && m > 0)) break;
    out.push_back(t);
  }
  return out;
}

const char* equation_name(char equation) {
  switch (equation) {
    case 'X': return "the surge force X";
    case 'Y': return "the sway force Y";
    default: return "the yaw moment N";
  }
}

ForcePlausibility force_plausibility(const HullModel& model, double max_rudder) {
  ForcePlausibility worst;
  const double u0 = model.approach_speed(), L = model.length();
  double worst_size = -1;
  for (const double uf : {0.5, 0.65, 0.8, 0.95, 1.1})
    for (const double vp : {-0.5, -0.25, 0.0, 0.25, 0.5})
      for (const double rp : {-1.0, -0.5, 0.0, 0.5, 1.0})
        for (const double df : {-1.0, -0.5, 0.0, 0.5, 1.0}) {
          const double u = uf * u0, v = vp * u, r = rp * u / L, delta = df * max_rudder;
          const auto a = model.accelerations(u, v, r, delta);
          const double scale = L / (u * u);
          const double nd[3] = {a[0] * scale, a[1] * scale, a[2] * scale * L};
          for (int e = 0; e < 3; ++e) {
            const double size = std::isnan(nd[e]) ? INFINITY : std::abs(nd[e]);
            if (size > worst_size) {
              worst_size = size;
              worst.equation = "XYN"[e];
              worst.acceleration = nd[e];
              worst.at = {(u - u0) / u, vp, rp, delta};
            }
          }
        }
  worst.plausible = std::isfinite(worst.acceleration) && std::abs(worst.acceleration) <= kMaxPlausibleAcceleration;
  // The terms to blame, in the model's own terms (a model without terms names none).
  model.visit([&](const auto& m) {
    if (const char e = m.driving_force(worst.at)) worst.equation = e;
    worst.terms = m.dominant_terms(worst.equation, worst.at);
  });
  return worst;
}

std::string describe(const NondimState& x) {
  return fmt::format("du' = {:.3g}, v' = {:.3g}, r' = {:.3g}, delta = {:.3g} deg", x.du, x.v, x.r, units::deg(x.delta));
}

}  // namespace shipman
