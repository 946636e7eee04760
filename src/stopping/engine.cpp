// The engine through the reversal, and the shaft's approach and rating (docs/stopping.md
// section 3).
#include "shipman/stopping/engine.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace shipman {

std::string_view engine_phase_name(EnginePhase phase) { return name_of(phase); }

double EngineApproach::power() const { return 2 * std::numbers::pi * revolutions * torque; }
double EngineApproach::rated_torque() const { return rated_power / (2 * std::numbers::pi * rated_revolutions); }

namespace {
/// Astern torque of an engine limited by `power` [W] and `limit` [N m]: the limit while the
/// shaft still turns ahead or slowly astern, the power's torque P / (2 pi |n|) beyond.
double astern_torque(double power, double limit, double n) {
  if (n >= 0) return -limit;
  return -std::min(limit, power / (2 * std::numbers::pi * -n));
}
}  // namespace

double engine_torque(const StoppingEngine& engine, const EngineApproach& a, EnginePhase phase, double t, double n) {
  switch (engine.kind) {
    case EngineKind::SteamTurbine: {
      const auto& s = engine.turbine;
      const double opened = s.reversal_time > 0 ? std::clamp(t / s.reversal_time, 0.0, 1.0) : 1.0;
      const double astern = astern_torque(s.astern_power * a.rated_power, s.torque_limit * a.rated_torque(), n);
      return (1 - opened) * a.torque + opened * astern;
    }
    case EngineKind::Diesel: {
      const auto& d = engine.diesel;
      switch (phase) {
        case EnginePhase::Reversing:
          return d.fuel_off_time > 0 ? a.torque * std::clamp(1 - t / d.fuel_off_time, 0.0, 1.0) : 0.0;
        case EnginePhase::Coasting: return 0;
        case EnginePhase::Braking: return n > 0 ? -d.brake_torque * a.rated_torque() : 0.0;
        case EnginePhase::Starting: return -d.start_torque * a.rated_torque();
        case EnginePhase::Astern:
          return astern_torque(d.astern_power * a.rated_power, d.torque_limit * a.rated_torque(), n);
      }
      return 0;
    }
    case EngineKind::Revolutions: return 0;
  }
  return 0;
}

EnginePhase next_engine_phase(const StoppingEngine& engine, const EngineApproach& a, EnginePhase phase,
                              double phase_start, double t, double n) {
  if (engine.kind == EngineKind::SteamTurbine || engine.kind == EngineKind::Revolutions) {
    // One change: the reversal (the steam's, or the commanded ramp) is complete.
    const double t_r = engine.kind == EngineKind::SteamTurbine ? engine.turbine.reversal_time
                                                              : engine.revolutions.reversal_time;
    return phase == EnginePhase::Reversing && t >= t_r ? EnginePhase::Astern : phase;
  }
  const auto& d = engine.diesel;
  switch (phase) {
    case EnginePhase::Reversing:
      return t >= d.fuel_off_time ? EnginePhase::Coasting : phase;
    case EnginePhase::Coasting:
      return n <= d.brake_revolutions * a.rated_revolutions ? EnginePhase::Braking : phase;
    case EnginePhase::Braking:
      return n <= 0 ? EnginePhase::Starting : phase;
    case EnginePhase::Starting:
      return t - phase_start >= d.restart_delay ? EnginePhase::Astern : phase;
    case EnginePhase::Astern: return phase;
  }
  return phase;
}

RevolutionsCommand commanded_revolutions(const RevolutionsData& r, double n0, double t) {
  const double target = -r.astern_revolutions * n0;
  if (r.reversal_time <= 0 || t >= r.reversal_time) return {target, 0};
  const double rate = (target - n0) / r.reversal_time;
  return {n0 + rate * std::max(t, 0.0), rate};
}

}  // namespace shipman
