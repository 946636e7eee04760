// The Abkowitz model: the prime system (docs/model.md section 2), the equations of motion
// and their mass matrix (sections 3, 3.1, 3.3), the accelerations (section 4).
#include "shipman/model/abkowitz.hpp"

#include "shipman/model/force_terms.hpp"
#include "shipman/model/straight_course.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace shipman {

AbkowitzModel::MassMatrix mass_matrix_of(const Coefficients& c, const RigidBody& rigid_body) {
  using enum Coef;
  if (rigid_body.terms != RigidBodyTerms::Separate) return {c[XUDOT], c[YVDOT], c[YRDOT], c[NVDOT], c[NRDOT]};
  // Hydrodynamic derivatives only: the left-hand side gets the rigid body's m', m' x'G, I'z.
  const double m = rigid_body.mass.value_or(0), mx = m * rigid_body.xg.value_or(0);
  return {m - c[XUDOT], m - c[YVDOT], mx - c[YRDOT], mx - c[NVDOT], rigid_body.iz.value_or(0) - c[NRDOT]};
}

AbkowitzModel make_model(const AbkowitzData& data, const ShipData& ship, const Coefficients& coefficients) {
  return AbkowitzModel(coefficients, ship.particulars.length_between_perpendiculars, ship.approach_speed, data.scaling,
                       data.rigid_body, data.forms);
}

AbkowitzModel::AbkowitzModel(const Coefficients& c, double length, double approach_speed,
                             SpeedScaling scaling, const RigidBody& rigid_body, const ModelForms& forms)
    : c_(c), length_(length), u0_(approach_speed), scaling_(scaling), forms_(forms), all_(c) {
  mass_ = mass_matrix_of(c_, rigid_body);
  if (rigid_body.terms == RigidBodyTerms::Separate) {
    rigid_form_ = RigidBodyForm::Full;
    rigid_mass_ = rigid_body.mass.value_or(0);
    rigid_xg_ = rigid_body.xg.value_or(0);
  } else if (scaling == SpeedScaling::TotalSpeed && rigid_body.mass) {
    rigid_form_ = RigidBodyForm::CentripeticCorrection;
    rigid_mass_ = *rigid_body.mass;
    rigid_xg_ = rigid_body.xg.value_or(0);
  }
  mass_det_ = mass_.yvdot * mass_.nrdot - mass_.yrdot * mass_.nvdot;
  plain_ = !forms_.any() && rigid_form_ == RigidBodyForm::None && all_.dense_only();
  if (forms_.thrust_polynomial) n0_ = shipman::approach_revolutions(*forms_.thrust_polynomial, u0_).n;
  if (const auto& s = forms_.slipstream) {
    const bool scaled_constants = s->induced_velocity_asymmetry;
    auto constant_side = [](const Monomial& m) { return m.equation != 'X' && m.degree() == 0; };
    hull_ = TermKernel(c_, [&](const Monomial& m) { return m.power[3] == 0 && !(scaled_constants && constant_side(m)); });
    rudder_ = TermKernel(c_, [](const Monomial& m) { return m.power[3] > 0; });
    c0_ = rudder_inflow(s->rudder, u0_, race_thrust(u0_, n0_)).speed;
  }
}

double AbkowitzModel::race_thrust(double u, double n) const {
  const SlipstreamForm& s = *forms_.slipstream;
  if (s.thrust_coefficient)
    return constant_kt_thrust(*s.thrust_coefficient, s.rudder.water_density, n, s.rudder.propeller_diameter);
  if (const auto& p = forms_.thrust_polynomial) return net_thrust(*p, u, n) / (p->propellers * (1 - p->thrust_deduction));
  return 0.0;
}

double AbkowitzModel::revolutions(double u) const {
  if (!forms_.thrust_polynomial) return 0;
  if (forms_.revolutions_law.kind == RevolutionsLawKind::Constant) return n0_;
  const RevolutionsResult n = revolutions_at_speed(*forms_.thrust_polynomial, forms_.revolutions_law, u, u0_, n0_);
  return n.ok() ? n.n : NAN;
}

Forces AbkowitzModel::form_forces(double u, double v, double r, double delta, double reference) const {
  const double inv = 1.0 / reference;
  const double du = (u - u0_) * inv, vp = v * inv, rp = r * length_ * inv;
  const double n = revolutions(u);
  Forces f;
  if (const auto& s = forms_.slipstream) {
    // The rudder terms at the effective angle in the race, scaled by (c/V)^2
    // (docs/propulsion-forms.md section 2).
    const RudderInflow inflow = rudder_inflow(s->rudder, u, race_thrust(u, n));
    const double x_r = s->rudder.rudder_position;
    const double e = effective_rudder_angle(delta, v, r, x_r, inflow.speed);
    f = hull_.evaluate(du, vp, rp, 0);
    const Forces rudder = rudder_.evaluate(du, vp, rp, e);
    const double cc = inflow.speed * inv * inflow.speed * inv;
    f.X += cc * rudder.X;
    f.Y += cc * rudder.Y;
    f.N += cc * rudder.N;
    if (s->hull_holds_approach_rudder) {
      const double held = hull_held_rudder_incidence(c0_, v, r, x_r) * inv * inv;
      f.Y += c_[Coef::YD] * held;
      f.N += c_[Coef::ND] * held;
    }
    if (s->induced_velocity_asymmetry) {
      const double a = asymmetry_factor(inflow.induced_velocity, reference);
      f.Y += c_[Coef::Y0] * a;
      f.N += c_[Coef::N0] * a;
    }
  } else {
    f = all_.evaluate(du, vp, rp, delta);
  }
  if (forms_.thrust_polynomial) f.X += thrust_polynomial_x_prime(*forms_.thrust_polynomial, u, n, reference);
  return f;
}

Forces AbkowitzModel::total_forces(double u, double v, double r, double delta) const {
  // Reference speed of the non-dimensionalisation (docs/model.md section 2).
  return forces_at(u, v, r, delta, scaling_ == SpeedScaling::ForwardSpeed ? u : std::hypot(u, v));
}

Forces AbkowitzModel::forces_at(double u, double v, double r, double delta, double ref) const {
  const double inv = 1.0 / ref;
  Forces f = forms_.any() ? form_forces(u, v, r, delta, ref)
                          : all_.evaluate((u - u0_) * inv, v * inv, r * length_ * inv, delta);
  if (rigid_form_ != RigidBodyForm::None) {
    const Forces rb = rigid_body_forces(v * inv, r * length_ * inv, u * inv);
    f.X += rb.X;
    f.Y += rb.Y;
    f.N += rb.N;
  }
  return f;
}

Forces AbkowitzModel::rigid_body_forces(double v, double r, double u_over_reference) const {
  switch (rigid_form_) {
    case RigidBodyForm::None: return {};
    case RigidBodyForm::CentripeticCorrection: {
      // YR and NR hold -m' r' and -m' x'G r': the rigid body's m u r taken with V for u.
      const double correction = rigid_mass_ * r * (1 - u_over_reference);
      return {0, correction, correction * rigid_xg_};
    }
    case RigidBodyForm::Full: {
      const double centripetal = rigid_mass_ * u_over_reference * r;
      return {rigid_mass_ * (v * r + rigid_xg_ * r * r), -centripetal, -centripetal * rigid_xg_};
    }
  }
  return {};
}

std::array<double, 3> AbkowitzModel::accelerations(double u, double v, double r, double delta) const {
  const double ref = scaling_ == SpeedScaling::ForwardSpeed ? u : std::hypot(u, v);
  Forces f;
  if (plain_) {  // the 1965 forms and terms: the factored kernel alone (the hot path, free of calls)
    const double inv = 1.0 / ref;
    f = all_.dense((u - u0_) * inv, v * inv, r * length_ * inv, delta);
  } else {
    f = forces_at(u, v, r, delta, ref);
  }
  const double udot_nd = f.X / mass_.xudot;
  const double vdot_nd = (mass_.nrdot * f.Y - mass_.yrdot * f.N) / mass_det_;
  const double rdot_nd = (mass_.yvdot * f.N - mass_.nvdot * f.Y) / mass_det_;
  const double scale = ref * ref / length_;
  return {udot_nd * scale, vdot_nd * scale, rdot_nd * scale / length_};
}

StateVector AbkowitzModel::rates(const StateVector& x, double delta) const {
  const auto a = accelerations(x[kU], x[kV], x[kR], delta);
  const auto p = pose_rates(x[kU], x[kV], x[kR], x[kPsi]);
  return {a[0], a[1], a[2], p[0], p[1], p[2]};
}

double AbkowitzModel::neutral_rudder() const {
  // f3(0, 0, 0, delta) = 0: a cubic in delta for the 1965 forms.
  return solve_neutral_rudder([&](double d) { return forms_.any() ? total_forces(u0_, 0, 0, d).N : forces(0, 0, 0, d).N; });
}

std::optional<std::pair<double, double>> AbkowitzModel::straight_equilibrium() const {
  return solve_straight_equilibrium([&](double v, double d) { return accelerations(u0_, v, 0.0, d); }, u0_,
                                    neutral_rudder());
}

Coefficients AbkowitzModel::linear_derivatives() const {
  using enum Coef;
  Coefficients c = c_;
  c[XUDOT] = mass_.xudot;
  c[YVDOT] = mass_.yvdot;
  c[YRDOT] = mass_.yrdot;
  c[NVDOT] = mass_.nvdot;
  c[NRDOT] = mass_.nrdot;
  if (!forms_.any()) {
    if (rigid_form_ == RigidBodyForm::Full) {  // -m' r' (u/V) at u = V
      c[YR] = c_[YR] - rigid_mass_;
      c[NR] = c_[NR] - rigid_mass_ * rigid_xg_;
    }
    return c;
  }
  // By central differences of everything on the right-hand side about u0, v = r = delta = 0
  // (du' = (u - u0)/u there, both scalings).
  set_linear_derivatives(c, [&](double u, double v, double r, double d) { return total_forces(u, v, r, d); }, u0_, length_);
  return c;
}

const DivergenceHints& AbkowitzModel::divergence_hints() {
  static const DivergenceHints hints{
      "a coefficient of wrong sign or magnitude",
      "X coefficients (resistance, propulsion) or XVR, XRR of wrong sign",
      "X coefficients of wrong sign (XU must be negative) or a motion that has blown up",
      "the ship is violently unstable or an N coefficient has the wrong sign",
      "the ship is strongly unstable or a Y/N coefficient has the wrong sign",
  };
  return hints;
}

std::string AbkowitzModel::surge_summary() const {
  if (!forms_.thrust_polynomial) return "";
  return fmt::format("thrust polynomial at n0 = {:.4g} rev/s", approach_revolutions());
}

char AbkowitzModel::driving_force(const NondimState& x) const { return largest_force(coefficients(), x); }

std::vector<ForceTerm> AbkowitzModel::dominant_terms(char equation, const NondimState& x) const {
  return shipman::dominant_terms(coefficients(), equation, x);
}

}  // namespace shipman
