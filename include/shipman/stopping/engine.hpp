#pragma once
/// The engine in a crash stop: its torque on the shaft, or the revolutions it imposes,
/// through the reversal from ahead to astern (docs/stopping.md section 3). Pure functions
/// of the time since "full astern", the revolutions and the engine's phase.

#include <array>
#include <string_view>

#include "shipman/core/enum_names.hpp"
#include "shipman/stopping/stopping_data.hpp"

namespace shipman {

/// Where the engine is in its reversal. The turbine and the commanded revolutions go from
/// `Reversing` to `Astern` when their reversal_time has passed; the diesel goes through all five.
enum class EnginePhase {
  Reversing,  ///< turbine: ahead steam closing, astern opening; revolutions: ramp; diesel: fuel cut
  Coasting,   ///< diesel: fuel off, the shaft windmills down
  Braking,    ///< diesel: air brake on the turning shaft
  Starting,   ///< diesel: starting air astern, the restart delay
  Astern,     ///< diesel: running astern on fuel; turbine: astern steam fully open; revolutions: command at the astern rpm
};
/// The names of EnginePhase in the crash stop's CSV and results.json histories (name_of).
template <>
struct EnumNames<EnginePhase> {
  static constexpr std::array<EnumName<EnginePhase>, 5> table{{{EnginePhase::Reversing, "reversing"},
                                                               {EnginePhase::Coasting, "coasting"},
                                                               {EnginePhase::Braking, "braking"},
                                                               {EnginePhase::Starting, "starting"},
                                                               {EnginePhase::Astern, "astern"}}};
};
/// name_of(phase).
std::string_view engine_phase_name(EnginePhase phase);

/// The approach condition, and the engine's rating the fractions of StoppingEngine refer to
/// (docs/stopping.md section 3): astern power and torque limits are fractions of the rated
/// power and torque, the diesel's brake revolutions a fraction of the rated revolutions.
struct EngineApproach {
  double revolutions = 0;  ///< n0 [rev/s] > 0
  double torque = 0;       ///< Q0 [N m] of one propeller at n0 on the approach course, > 0
  double power() const;    ///< P0 = 2 pi n0 Q0 [W]
  double rated_power = 0;        ///< [W] per shaft; the approach power when the file gives none
  double rated_revolutions = 0;  ///< [rev/s]; n0 (P_rated / P0)^(1/3) (the propeller law) when not given
  double rated_torque() const;   ///< P_rated / (2 pi n_rated) [N m]
};

/// Engine torque on one shaft [N m] (positive drives ahead) at time `t` [s] after the order,
/// revolutions `n` [rev/s], in `phase`. For EngineKind::Revolutions there is no torque (0).
double engine_torque(const StoppingEngine& engine, const EngineApproach& approach, EnginePhase phase, double t,
                     double n);

/// The phase after a step that ended at time `t` with revolutions `n`, from `phase`;
/// `phase_start` [s] is when `phase` began (the restart delay counts from it).
EnginePhase next_engine_phase(const StoppingEngine& engine, const EngineApproach& approach, EnginePhase phase,
                              double phase_start, double t, double n);

/// The commanded revolutions [rev/s] of EngineKind::Revolutions at time t: a linear ramp
/// from n0 to -astern_revolutions n0 over reversal_time (a step at t = 0 when that is 0),
/// and its rate [rev/s^2].
struct RevolutionsCommand {
  double n = 0;
  double rate = 0;
};
RevolutionsCommand commanded_revolutions(const RevolutionsData& r, double n0, double t);

}  // namespace shipman
