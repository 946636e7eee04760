#pragma once
/// IMO Standards for Ship Manoeuvrability, Resolution MSC.137(76) (2002), with the
/// explanatory notes MSC/Circ.1053; definitions in docs/imo.md. L is the length between
/// perpendiculars [m] and V the approach (test) speed [m/s], as the resolution uses them.

#include <optional>
#include <string>
#include <vector>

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

/// One criterion: the measured value against its limit (both in `unit`).
struct Criterion {
  std::string name;        ///< e.g. "turning ability, port: advance"
  std::string reference;   ///< paragraph of MSC.137(76)
  std::string unit;        ///< "L" (ship lengths) or "deg"
  std::optional<double> value;   ///< empty: not assessed
  double limit = 0;
  std::string note;        ///< why not assessed, or how measured
  bool assessed() const { return value.has_value(); }
  double margin() const { return limit - value.value_or(limit); }  ///< > 0: passes
  bool passes() const { return assessed() && *value <= limit; }
};

struct Assessment {
  double length = 0;       ///< L [m]
  double speed = 0;        ///< V [m/s]
  double l_over_v() const { return length / speed; }
  std::vector<Criterion> criteria;
  /// true when every assessed criterion passes (criteria not assessed do not count).
  bool passes() const;
};

}  // namespace shipman::imo
