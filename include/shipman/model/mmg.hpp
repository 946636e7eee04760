#pragma once
/// The MMG standard method (Yasukawa & Yoshimura 2015, J. Mar. Sci. Technol. 20:37-52) as a
/// second hull model: docs/mmg.md writes out its equations with the paper's numbers (as the
/// open transcriptions cite them: docs/mmg.md says which are not yet checked against the paper).
/// Hull, propeller and rudder forces are separate modules; the motion equations are taken
/// at midship with the centre of gravity at x_G. The model is const, like AbkowitzModel.
///
/// Signs: shipman's axes (docs/conventions.md) with one exception handled here only: the
/// paper's rudder angle is + to starboard (a + angle turns the ship to starboard), shipman's
/// is + to port, so the paper's delta = -(shipman's rudder angle).

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "shipman/core/state.hpp"
#include "shipman/model/coefficients.hpp"
#include "shipman/model/divergence_hints.hpp"
#include "shipman/model/mmg_parameters.hpp"
#include "shipman/model/term_kernel.hpp"

namespace shipman {

/// The forces of the three modules at one state, dimensional ([N], [N m]), at midship.
struct MmgForceParts {
  Forces hull, propeller, rudder;
  Forces total() const {
    return {hull.X + propeller.X + rudder.X, hull.Y + propeller.Y + rudder.Y, hull.N + propeller.N + rudder.N};
  }
};

/// The flow at the propeller and the rudder at one state (what the forces are made of).
struct MmgFlow {
  double wake = 0;          ///< 1 - w_P
  double advance = 0;       ///< J_P
  double kt = 0;            ///< K_T(J_P)
  double thrust = 0;        ///< T [N]
  double rudder_inflow_u = 0, rudder_inflow_v = 0;  ///< u_R, v_R [m/s]
  double rudder_incidence = 0;  ///< alpha_R [rad], in the paper's sign (+ to starboard)
  double normal_force = 0;  ///< F_N [N]
};

/// The straight course at U0 with the constant revolutions: the report's self-propulsion point.
struct MmgSelfPropulsion {
  double revolutions = 0;  ///< n_P [rev/s]
  bool solved = false;     ///< n_P solved for X = 0 (not given)
  double advance = 0;      ///< J_P
  double kt = 0;           ///< K_T
  double wake = 0;         ///< 1 - w_P0
  double thrust = 0;       ///< T [N]
  double resistance = 0;   ///< R_0 = 1/2 rho L d U0^2 R'_0 [N]
  double surge_force = 0;  ///< X on the straight course [N]: 0 when n_P is solved
};

/// n_P [rev/s] > 0 with (1 - t_P) T = R_0 on the straight course at `speed` [m/s], or
/// nothing when K_T gives no positive thrust there.
std::optional<double> mmg_self_propulsion_revolutions(const MmgParameters& p, double length, double speed);

class MmgModel {
 public:
  /// `length` L [m] > 0, `approach_speed` U0 [m/s] > 0; the parameters checked by validate().
  MmgModel(const MmgParameters& parameters, double length, double approach_speed);

  /// The three modules' forces at midship velocities u, v [m/s], r [rad/s] and shipman's
  /// rudder angle `delta` [rad] (+ to port).
  MmgForceParts force_parts(double u, double v, double r, double delta) const;
  /// Their sum.
  Forces forces(double u, double v, double r, double delta) const { return force_parts(u, v, r, delta).total(); }
  /// The flow the propeller and the rudder see there.
  MmgFlow flow(double u, double v, double r, double delta) const;

  /// udot [m/s^2], vdot [m/s^2], rdot [rad/s^2]: the paper's eq. (4) solved for them.
  std::array<double, 3> accelerations(double u, double v, double r, double delta) const;
  StateVector rates(const StateVector& x, double delta) const;

  /// The rudder angle with N = 0 on the straight course at U0 (0 for the symmetric MMG hull).
  double neutral_rudder() const;
  /// v [m/s] and rudder angle [rad] with vdot = rdot = 0 at u = U0, r = 0.
  std::optional<std::pair<double, double>> straight_equilibrium() const;

  /// The linear derivatives on the approach course in the 1965 identifiers (XU, YV, YR, YD,
  /// NV, NR, ND and the five mass terms; forces over 1/2 rho L^2 u^2, the rigid body
  /// included), for the linear stability analysis: the same analysis as for an Abkowitz set.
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

  /// n_P [rev/s], constant through every maneuver.
  double revolutions() const { return n_; }
  /// The same, as every hull model names it (HullModel::approach_revolutions).
  double approach_revolutions() const { return n_; }
  MmgSelfPropulsion self_propulsion() const;

  const MmgParameters& parameters() const { return p_; }
  double length() const { return length_; }
  double approach_speed() const { return u0_; }
  double mass() const { return mass_; }

 private:
  /// flow() at the total speed U, drift beta and r' = r L/U force_parts() has already formed.
  MmgFlow flow_at(double u, double U, double beta, double r_prime, double delta) const;
  /// The right-hand side of eq. (4) with the rigid-body terms moved to it, dimensional.
  Forces right_hand_side(double u, double v, double r, double delta) const;

  MmgParameters p_;
  double length_, u0_;
  double n_ = 0;
  double mass_ = 0;                  // m = rho nabla
  double m_x_ = 0, m_y_ = 0, j_z_ = 0;  // added masses [kg], [kg m^2]
  double inertia_ = 0;               // I_zG + x_G^2 m + J_z [kg m^2]
  double half_rho_ld_ = 0;           // 1/2 rho L d
  double thrust_scale_ = 0;          // rho D_P^4: T = rho n^2 D_P^4 K_T
};

struct ShipData;
/// The MMG model of a ship whose `[model] type` is "mmg" (model/hull_data.hpp); `ship` gives
/// L and U0, the Abkowitz coefficients are not its.
MmgModel make_model(const MmgParameters& data, const ShipData& ship, const Coefficients& coefficients);

}  // namespace shipman
