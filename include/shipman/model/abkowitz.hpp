#pragma once
/// The nonlinear Abkowitz model of docs/model.md sections 2-4: the terms of f1, f2, f3 the
/// coefficient set gives (and only those), the rigid-body terms, the rudder-inflow and
/// propulsion forms of the ship file (docs/propulsion-forms.md), the mass-matrix solve.
/// The model is const; simulators only change state.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shipman/core/state.hpp"
#include "shipman/model/coefficients.hpp"
#include "shipman/model/divergence_hints.hpp"
#include "shipman/model/ship.hpp"
#include "shipman/model/term_kernel.hpp"

namespace shipman {

class AbkowitzModel {
 public:
  /// The mass-matrix terms in use: XUDOT, YVDOT, YRDOT, NVDOT, NRDOT with the rigid body.
  struct MassMatrix {
    double xudot = 0, yvdot = 0, yrdot = 0, nvdot = 0, nrdot = 0;
  };

  /// `length` L [m] > 0, `approach_speed` u0 [m/s] > 0. The coefficient set must have
  /// a positive determinant of the mass matrix (checked by validate()). `rigid_body` says
  /// whether the coefficients hold the rigid body (docs/model.md section 3.3); `forms`
  /// the rudder inflow and the propulsion (checked by validate()).
  AbkowitzModel(const Coefficients& c, double length, double approach_speed,
                SpeedScaling scaling, const RigidBody& rigid_body = {}, const ModelForms& forms = {});

  /// f1, f2, f3 at non-dimensional du', v', r' and rudder delta [rad]: the sum of the
  /// coefficient set's terms (equation 10), without the rigid-body terms and the forms
  /// the model adds.
  Forces forces(double du, double v, double r, double delta) const { return all_.evaluate(du, v, r, delta); }

  /// The rigid-body terms added to f1, f2, f3 (docs/model.md section 3.3) at v', r' and the
  /// ratio u/V of the forward to the reference speed: none with the 1965 tables in the
  /// forward-speed scaling; m' r' (1 - u/V) in Y (m' x'G in N) for included rigid-body
  /// parts in the total-speed scaling; all of them for hydrodynamic-only coefficients.
  Forces rigid_body_forces(double v, double r, double u_over_reference) const;

  /// Everything on the right-hand side, non-dimensional, at the body velocities u, v
  /// [m/s], r [rad/s] and rudder angle delta [rad]: the terms, the rigid body, the forms.
  Forces total_forces(double u, double v, double r, double delta) const;

  const MassMatrix& mass_matrix() const { return mass_; }

  /// Dimensional accelerations (udot [m/s^2], vdot [m/s^2], rdot [rad/s^2]) at the body
  /// velocities of `x` and rudder angle `delta` [rad] (equations 11-15).
  std::array<double, 3> accelerations(double u, double v, double r, double delta) const;

  /// Full state derivative dx/dt (accelerations and pose rates).
  StateVector rates(const StateVector& x, double delta) const;

  /// Rudder angle [rad] that holds the yaw moment on a straight course at u0 with
  /// v = r = 0: the root of f3(0, 0, 0, delta) = 0 nearest zero (docs/model.md section 8.3).
  double neutral_rudder() const;

  /// Straight-course equilibrium at u = u0, r = 0: the lateral velocity v [m/s] and rudder
  /// angle [rad] with f2 = f3 = 0 (the asymmetric terms make v non-zero); Newton from
  /// (0, neutral). Nothing when it does not converge.
  std::optional<std::pair<double, double>> straight_equilibrium() const;

  /// The propeller revolutions [rev/s] at ship speed u under the thrust polynomial's
  /// law; 0 without a thrust polynomial. NaN when the law has no solution there.
  double revolutions(double u) const;
  /// n0 [rev/s] of the thrust polynomial on the approach course; 0 without one.
  double approach_revolutions() const { return n0_; }

  /// The linear derivatives of the right-hand side on the approach course, in the 1965
  /// identifiers with the rigid body included (XU, YV, YR, YD, NV, NR, ND and the five
  /// mass terms), for the linear stability analysis: the coefficients themselves for
  /// the 1965 forms, with -m' and -m' x'G in YR, NR for hydrodynamic-only ones, and
  /// derivatives of total_forces by central differences with the rudder and propulsion
  /// forms.
  Coefficients linear_derivatives() const;

  /// The divergence diagnosis's words for this model's inputs (maneuver/hull_dynamics.cpp).
  static const DivergenceHints& divergence_hints();
  /// How the model makes its surge force beyond the coefficients, in a few words for
  /// `shipman check` ("" when by the coefficients alone).
  std::string surge_summary() const;
  /// The force that drives the motion at `x` ('X', 'Y' or 'N'), or 0 when the model cannot tell.
  char driving_force(const NondimState& x) const;
  /// The terms that make equation `equation` at `x`, largest first, at most 3; none for a
  /// model without terms.
  std::vector<ForceTerm> dominant_terms(char equation, const NondimState& x) const;

  const Coefficients& coefficients() const { return c_; }
  const ModelForms& forms() const { return forms_; }
  double length() const { return length_; }
  double approach_speed() const { return u0_; }
  SpeedScaling scaling() const { return scaling_; }

 private:
  enum class RigidBodyForm { None, CentripeticCorrection, Full };
  Forces form_forces(double u, double v, double r, double delta, double reference) const;
  Forces forces_at(double u, double v, double r, double delta, double reference) const;
  /// Thrust [N] of the propeller ahead of the rudder at u and n: KT rho n^2 D^4 with the
  /// slipstream's KT, else the thrust polynomial's net thrust / (N_p (1 - t)).
  double race_thrust(double u, double n) const;

  Coefficients c_;
  double length_;
  double u0_;
  SpeedScaling scaling_;
  ModelForms forms_;
  MassMatrix mass_;
  double mass_det_;  // YVDOT NRDOT - YRDOT NVDOT
  RigidBodyForm rigid_form_ = RigidBodyForm::None;
  bool plain_ = true;  // no rigid-body terms to add and no forms: the terms are the forces
  double rigid_mass_ = 0, rigid_xg_ = 0;
  TermKernel all_;     // every term
  TermKernel hull_;    // with the slipstream: the terms without delta (less Y0, N0 when they scale)
  TermKernel rudder_;  // with the slipstream: the terms with delta
  double n0_ = 0;      // approach revolutions [rev/s]
  double c0_ = 0;      // approach rudder inflow [m/s]
};

/// The mass matrix `c` and `rigid_body` make (docs/model.md sections 3.1 and 3.3): the five
/// DOT coefficients as given, or, for hydrodynamic-only coefficients, m' - XUDOT, m' - YVDOT,
/// m' x'G - YRDOT, m' x'G - NVDOT, I'z - NRDOT.
AbkowitzModel::MassMatrix mass_matrix_of(const Coefficients& c, const RigidBody& rigid_body);

/// The Abkowitz model of a ship whose `[model] type` is "abkowitz" (model/hull_data.hpp),
/// with `coefficients`: the ship's, or a prediction's with the fitted X terms in place.
AbkowitzModel make_model(const AbkowitzData& data, const ShipData& ship, const Coefficients& coefficients);

}  // namespace shipman
