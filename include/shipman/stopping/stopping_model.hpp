#pragma once
/// The ship in a crash stop (docs/stopping.md section 4): the hull model's sway and yaw
/// blended into a low-speed model as the speed falls, a surge equation that holds to zero
/// speed and astern, the four-quadrant propeller and the shaft. Valid for both hull models:
/// it reads the HullModel through its accelerations and linear derivatives only. The
/// propeller: docs/stopping.md section 2; the shaft: section 3.
///
/// State: u, v, r, psi, x0, y0 (as the manoeuvring state, docs/conventions.md), n the
/// shaft revolutions [rev/s], s the distance run along the track [m].

#include <array>
#include <string>

#include "shipman/model/coefficients.hpp"
#include "shipman/model/hull_model.hpp"
#include "shipman/propulsion/four_quadrant.hpp"
#include "shipman/stopping/engine.hpp"
#include "shipman/stopping/stopping_data.hpp"

namespace shipman {

enum StoppingIndex : std::size_t { kStopU = 0, kStopV, kStopR, kStopPsi, kStopX0, kStopY0, kStopN, kStopTrack, kStopStateSize };
using StoppingState = std::array<double, kStopStateSize>;

/// The forces of one evaluation, for the histories.
struct StoppingForces {
  double thrust = 0;         ///< of one propeller [N], positive ahead
  double torque = 0;         ///< propeller torque of one propeller [N m]
  double engine_torque = 0;  ///< [N m]; for commanded revolutions, equal to the propeller's
  double resistance = 0;     ///< R(u) [N]
  double blend = 0;          ///< weight of the manoeuvring model in sway and yaw, 0..1
  double pitch_angle = 0;    ///< beta [rad] (0 for the thrust polynomial)
};

class StoppingModel {
 public:
  /// `hull` must outlive the model. Throws InputError when the approach has no
  /// self-propulsion point with this propeller (no n0 > 0 with T_net(u0, n0) = R(u0)).
  StoppingModel(const HullModel& hull, const StoppingData& data);

  /// d/dt of the state at time t [s] with rudder `delta` [rad] and engine `phase`;
  /// `forces`, when given, receives the forces.
  StoppingState rates(double t, const StoppingState& x, double delta, EnginePhase phase,
                      StoppingForces* forces = nullptr) const;

  double resistance(double u) const;                ///< R(u) [N], u|u| below the table
  double propeller_thrust(double u, double n) const;  ///< one propeller [N]
  double propeller_torque(double u, double n) const;  ///< one propeller [N m]
  /// Weight of the manoeuvring model at forward speed u: 1 above blend_high u0, 0 below
  /// blend_low u0, a smoothstep 3 s^2 - 2 s^3 between.
  double blend(double u) const;

  const EngineApproach& approach() const { return approach_; }
  double approach_speed() const { return u0_; }
  double length() const { return length_; }
  const StoppingData& data() const { return data_; }
  const HullModel& hull() const { return hull_; }
  double surge_mass() const { return surge_mass_; }  ///< m + m_x [kg]

 private:
  std::array<double, 2> low_speed_forces(double u, double v, double r, double delta) const;  // Y [N], N [N m]
  const HullModel& hull_;
  StoppingData data_;
  double length_ = 0, u0_ = 0, rho_ = 0;
  double surge_mass_ = 0, sway_mass_ = 0;        // m + m_x, m + m_y [kg]
  double m_vv_ = 0, m_vr_ = 0, m_rv_ = 0, m_rr_ = 0, det_ = 0;  // low-speed sway-yaw mass matrix
  double y_v_ = 0, y_r_ = 0, y_d_ = 0, n_v_ = 0, n_r_ = 0, n_d_ = 0;  // dimensional per unit u
  std::optional<FourQuadrantPropeller> four_quadrant_;
  EngineApproach approach_;
};

/// The self-propulsion revolutions with `thrust(n)` the net thrust [N] at u0 of all
/// propellers and `resistance` R(u0) [N]: the lowest n > 0 with thrust(n) = R (a scan by
/// factors of 1.5 from 1e-3 rev/s, then TOMS 748 to 4 eps relative); 0 when there is none
/// below 1e4 rev/s, when thrust(0) >= R, or when the root finder does not converge in 200
/// evaluations.
double self_propulsion_revolutions(const std::function<double(double)>& net_thrust, double resistance);

}  // namespace shipman
