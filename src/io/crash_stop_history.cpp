#include "shipman/io/crash_stop_history.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "shipman/core/units.hpp"

namespace shipman {
namespace {

CrashStopRow row_of(const Trajectory& tr, std::size_t i) {
  const Sample& s = tr[i];
  CrashStopRow r;
  r.t = s.t;
  r.u = s.x.u;
  r.v = s.x.v;
  r.r = s.x.r;
  r.heading = s.x.psi;
  r.advance = s.x.x0;
  r.transfer = s.x.y0;
  r.track = tr.column(i, kColumnTrack);
  r.revolutions = tr.column(i, kColumnRevolutions);
  r.rudder = s.rudder;
  r.thrust = tr.column(i, kColumnThrust);
  r.torque = tr.column(i, kColumnTorque);
  r.engine_torque = tr.column(i, kColumnEngineTorque);
  r.power = 2 * std::numbers::pi * r.revolutions * r.torque;
  r.resistance = tr.column(i, kColumnResistance);
  r.blend = tr.column(i, kColumnBlend);
  r.phase = engine_phase_name(engine_phase_at(tr, i));
  return r;
}

/// Linear between a and b at weight w of b; the phase is a's (it changes at step ends).
CrashStopRow between(const CrashStopRow& a, const CrashStopRow& b, double w) {
  auto mix = [w](double p, double q) { return p + w * (q - p); };
  CrashStopRow r = a;
  r.t = mix(a.t, b.t);
  r.u = mix(a.u, b.u);
  r.v = mix(a.v, b.v);
  r.r = mix(a.r, b.r);
  r.heading = mix(a.heading, b.heading);
  r.advance = mix(a.advance, b.advance);
  r.transfer = mix(a.transfer, b.transfer);
  r.track = mix(a.track, b.track);
  r.revolutions = mix(a.revolutions, b.revolutions);
  r.rudder = mix(a.rudder, b.rudder);
  r.thrust = mix(a.thrust, b.thrust);
  r.torque = mix(a.torque, b.torque);
  r.engine_torque = mix(a.engine_torque, b.engine_torque);
  r.power = 2 * std::numbers::pi * r.revolutions * r.torque;
  r.resistance = mix(a.resistance, b.resistance);
  r.blend = mix(a.blend, b.blend);
  return r;
}

}  // namespace

std::vector<CrashStopRow> crash_stop_rows(const CrashStopRun& run, double interval) {
  std::vector<CrashStopRow> rows;
  const Trajectory& tr = run.trajectory;
  if (tr.empty()) return rows;
  if (!(interval > 0)) {
    rows.reserve(tr.size());
    for (std::size_t i = 0; i < tr.size(); ++i) rows.push_back(row_of(tr, i));
    return rows;
  }
  const double t0 = tr.front().t, t_end = tr.back().t;
  std::size_t k = 0;  // tr[k].t <= t < tr[k + 1].t
  for (int i = 0;; ++i) {
    const double t = t0 + i * interval;
    if (t >= t_end - 1e-9) break;
    while (k + 1 < tr.size() && tr[k + 1].t <= t) ++k;
    const CrashStopRow a = row_of(tr, k);
    if (k + 1 >= tr.size() || tr[k].t == t) {
      rows.push_back(a);
      continue;
    }
    const CrashStopRow b = row_of(tr, k + 1);
    rows.push_back(between(a, b, (t - a.t) / (b.t - a.t)));
  }
  rows.push_back(row_of(tr, tr.size() - 1));
  return rows;
}

std::string crash_stop_csv(const std::vector<CrashStopRow>& rows) {
  std::string out =
      "t [s],advance [m],transfer [m],track [m],u [m/s],v [m/s],heading [deg],yaw rate [deg/s],rudder [deg],"
      "revolutions [rev/s],thrust [N],torque [N m],engine torque [N m],power [W],resistance [N],blend,phase\n";
  for (const CrashStopRow& r : rows)
    out += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.t, r.advance, r.transfer, r.track, r.u,
                       r.v, units::deg(r.heading), units::deg(r.r), units::deg(r.rudder), r.revolutions, r.thrust,
                       r.torque, r.engine_torque, r.power, r.resistance, r.blend, r.phase);
  return out;
}

}  // namespace shipman
