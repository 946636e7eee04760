#pragma once
/// IMO Standards for Ship Manoeuvrability, Resolution MSC.137(76) (2002), with the
/// explanatory notes MSC/Circ.1053; definitions in docs/imo.md section 1 (the stopping
/// criterion 5.5: docs/stopping.md section 5). L is the length between
/// perpendiculars [m] and V the approach (test) speed [m/s], as the resolution uses them.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "shipman/core/enum_names.hpp"

namespace shipman::imo {

/// Limit on the first overshoot of the 10/10 zig-zag [deg] for L/V [s]:
/// 10 below 10 s, 20 from 30 s, 5 + 0.5 (L/V) between (MSC.137(76) 5.4.1).
double first_overshoot_limit_10_10(double l_over_v);
/// Limit on the second overshoot of the 10/10 zig-zag [deg]: 25 below 10 s, 40 from
/// 30 s, 17.5 + 0.75 (L/V) between (MSC.137(76) 5.4.2).
double second_overshoot_limit_10_10(double l_over_v);
inline constexpr double kFirstOvershootLimit20_20 = 25.0;  ///< [deg] (5.4.3)
inline constexpr double kAdvanceLimit = 4.5;               ///< advance <= 4.5 L (5.2.1)
inline constexpr double kTacticalDiameterLimit = 5.0;      ///< tactical diameter <= 5 L
inline constexpr double kInitialTurningLimit = 2.5;        ///< distance <= 2.5 L at 10 deg (5.3)
inline constexpr double kTrackReachLimit = 15.0;           ///< stopping track reach <= 15 L (5.5)
/// The Administration may allow more for ships of large displacement, "but should in no
/// case exceed 20 ship lengths" (MSC.137(76) 5.3.4).
inline constexpr double kTrackReachLargeShipLimit = 20.0;

/// One criterion: the measured value against its limit (both in `unit`).
struct Criterion {
  std::string name;        ///< e.g. "turning ability, port: advance"
  std::string reference;   ///< paragraph of MSC.137(76)
  std::string unit;        ///< "L" (ship lengths) or "deg"
  std::optional<double> value;   ///< empty: not assessed
  double limit = 0;
  std::string note;        ///< why not assessed, or how measured
  /// false for a criterion this model cannot assess at all (5.5 stopping: no astern
  /// thrust); the verdict is over the criteria within scope and says which are outside.
  bool within_scope = true;
  bool assessed() const { return value.has_value(); }
  double margin() const { return limit - value.value_or(limit); }  ///< > 0: passes
  bool passes() const { return assessed() && *value <= limit; }
};

/// The verdict on a ship: a verdict needs every criterion within the model's scope assessed.
enum class Verdict {
  Passes,      ///< every criterion within scope assessed, and every one passes
  Fails,       ///< an assessed criterion fails (whatever the others)
  Incomplete,  ///< none fails, but a criterion within scope was not assessed: no verdict
};
}  // namespace shipman::imo

namespace shipman {
/// The names of Verdict in results.json's imo.verdict (name_of).
template <>
struct EnumNames<imo::Verdict> {
  static constexpr std::array<EnumName<imo::Verdict>, 3> table{
      {{imo::Verdict::Passes, "pass"}, {imo::Verdict::Fails, "fail"}, {imo::Verdict::Incomplete, "incomplete"}}};
};
}  // namespace shipman

namespace shipman::imo {

/// name_of(v), as a C string.
const char* verdict_name(Verdict v);

struct Assessment {
  double length = 0;       ///< L [m]
  double speed = 0;        ///< V [m/s]
  double l_over_v() const { return length / speed; }
  std::vector<Criterion> criteria;
  Verdict verdict() const;
  /// verdict() == Passes.
  bool passes() const;
  std::size_t within_scope() const;  ///< criteria the model can assess (12 of 13: not 5.5)
  std::size_t assessed() const;      ///< of those, how many were
  std::size_t failed() const;        ///< assessed and failing
  /// The verdict in a sentence, with the counts: "meets all 12 criteria within the
  /// model's scope; not assessed: 5.5 (outside the model)", "fails 2 of 12 assessed
  /// criteria ...", "no verdict: 3 of 12 criteria within the model's scope not assessed ...".
  std::string summary() const;
};

}  // namespace shipman::imo
