#pragma once
/// The ship's state in the horizontal plane and recorded trajectories.
/// Axes and signs: docs/conventions.md (docs/model.md section 1). SI units, radians.

#include <array>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

namespace shipman {

/// Indices of the state vector x = (u, v, r, psi, x0, y0) used by the integrators.
enum StateIndex : std::size_t { kU = 0, kV, kR, kPsi, kX0, kY0, kStateSize };
using StateVector = std::array<double, kStateSize>;

/// Body-axis velocities and earth-axis pose of the ship's origin.
struct State {
  double u = 0;    ///< forward velocity [m/s]
  double v = 0;    ///< lateral velocity, positive to starboard [m/s]
  double r = 0;    ///< yaw rate, positive turning to starboard [rad/s]
  double psi = 0;  ///< heading, positive to starboard, unwrapped [rad]
  double x0 = 0;   ///< earth-axis position along the initial course (advance) [m]
  double y0 = 0;   ///< earth-axis position to starboard of it (transfer) [m]

  StateVector vector() const { return {u, v, r, psi, x0, y0}; }
  static State from(const StateVector& x) { return {x[kU], x[kV], x[kR], x[kPsi], x[kX0], x[kY0]}; }
  double speed() const { return std::hypot(u, v); }         ///< total speed U [m/s]
  double drift() const { return std::atan2(-v, u); }        ///< drift angle beta [rad]
  bool finite() const {
    return std::isfinite(u) && std::isfinite(v) && std::isfinite(r) && std::isfinite(psi) &&
           std::isfinite(x0) && std::isfinite(y0);
  }
};

/// Earth-axis rates of the pose (psi, x0, y0) for body velocities u, v, r at heading psi
/// (docs/model.md section 4, the report's (13)).
inline std::array<double, 3> pose_rates(double u, double v, double r, double psi) {
  const double c = std::cos(psi), s = std::sin(psi);
  return {r, u * c - v * s, u * s + v * c};
}

/// One recorded instant: state, its time derivative, and the rudder angle.
struct Sample {
  double t = 0;            ///< time after execute [s]
  State x;                 ///< state at t
  StateVector xdot{};      ///< dx/dt at t (same layout as StateVector)
  double rudder = 0;       ///< rudder angle delta, positive = port [rad]
  double rudder_rate = 0;  ///< d(delta)/dt [rad/s]
};

/// A named column a trajectory records beside the six states of each sample: a further state of
/// the model (the shaft's revolutions), or a quantity the model computes at the sample (the
/// thrust). The model that is simulated declares them (docs/architecture.md section 3).
struct TrajectoryColumn {
  std::string_view key;  ///< the results.json and Python name, its unit in it: "revolutions_rev_s", "thrust_N", "blend"
};

/// A time history of samples, increasing in t, with the model's further columns (none for the
/// 3-DOF manoeuvring models). Analysis sees only this, never the model, so it works as well
/// on sea-trial data (with derivatives estimated).
class Trajectory {
 public:
  using Samples = std::vector<Sample>;
  /// Declares the further columns every sample carries (a static table of the model's); clears.
  void set_columns(std::span<const TrajectoryColumn> columns) {
    clear();
    columns_ = columns;
  }
  std::span<const TrajectoryColumn> columns() const { return columns_; }
  /// Appends a sample; `extra` holds one value per column, at least columns().size() (nothing
  /// when there are none).
  void push(const Sample& s, std::span<const double> extra = {}) {
    samples_.push_back(s);
    if (!columns_.empty()) {
      assert(extra.size() >= columns_.size());
      extra_.insert(extra_.end(), extra.begin(), extra.begin() + static_cast<std::ptrdiff_t>(columns_.size()));
    }
  }
  const Samples& samples() const { return samples_; }
  bool empty() const { return samples_.empty(); }
  std::size_t size() const { return samples_.size(); }
  const Sample& front() const { return samples_.front(); }
  const Sample& back() const { return samples_.back(); }
  const Sample& operator[](std::size_t i) const { return samples_[i]; }
  /// Column `c` of sample `i`.
  double column(std::size_t i, std::size_t c) const { return extra_[i * columns_.size() + c]; }
  /// The columns' values, sample after sample (columns().size() per sample).
  const std::vector<double>& column_values() const { return extra_; }
  void clear() {
    samples_.clear();
    extra_.clear();
  }

  /// State at time t by cubic Hermite interpolation between the enclosing samples
  /// (third order, using the stored derivatives; docs/model.md section 5.3). t is clamped to
  /// the recorded range.
  State at(double t) const;
  /// Rudder angle at t, interpolated linearly [rad].
  double rudder_at(double t) const;

 private:
  std::size_t segment(double t) const;
  Samples samples_;
  std::span<const TrajectoryColumn> columns_;
  std::vector<double> extra_;
};

}  // namespace shipman
