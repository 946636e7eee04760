#include "shipman/io/history_csv.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include "shipman/core/units.hpp"

namespace shipman {

std::string history_csv(const Trajectory& trajectory) {
  // Shortest round-trip form of every number: a row is about 170 characters, and a
  // classic spiral has 34 000 rows, so the buffer is sized once and the format compiled.
  fmt::memory_buffer out;
  out.reserve(200 * (trajectory.size() + 1));
  fmt::format_to(std::back_inserter(out), FMT_COMPILE("{}"),
                 "t [s],rudder [deg],advance [m],transfer [m],speed [kn],heading [deg],yaw rate [deg/s],"
                 "drift [deg],u [m/s],v [m/s]\n");
  for (const Sample& s : trajectory.samples())
    fmt::format_to(std::back_inserter(out), FMT_COMPILE("{},{},{},{},{},{},{},{},{},{}\n"), s.t,
                   units::deg(s.rudder), s.x.x0, s.x.y0, s.x.speed() / units::kKnot, units::deg(s.x.psi),
                   units::deg(s.x.r), units::deg(s.x.drift()), s.x.u, s.x.v);
  return fmt::to_string(out);
}

}  // namespace shipman
