#include "shipman/io/history_csv.hpp"

#include <algorithm>
#include <fmt/compile.h>
#include <fmt/format.h>

#include "shipman/core/units.hpp"

namespace shipman {
namespace {

constexpr std::size_t kPieceRows = 1024;

void append_rows(const Trajectory& trajectory, std::size_t begin, std::size_t end, std::string& text) {
  fmt::memory_buffer row;
  auto out = std::back_inserter(row);
  if (begin == 0)
    fmt::format_to(out, FMT_COMPILE("{}"),
                   "t [s],rudder [deg],advance [m],transfer [m],speed [kn],heading [deg],yaw rate [deg/s],"
                   "drift [deg],u [m/s],v [m/s]\n");
  for (std::size_t i = begin; i < end; ++i) {
    const Sample& s = trajectory[i];
    fmt::format_to(out, FMT_COMPILE("{},{},{},{},{},{},{},{},{},{}\n"), s.t, units::deg(s.rudder), s.x.x0, s.x.y0,
                   s.x.speed() / units::kKnot, units::deg(s.x.psi), units::deg(s.x.r), units::deg(s.x.drift()),
                   s.x.u, s.x.v);
    if (row.size() > 16384) {
      text.append(row.data(), row.size());
      row.clear();
    }
  }
  text.append(row.data(), row.size());
}

}  // namespace

std::string history_csv(const Trajectory& trajectory) {
  std::string text;
  text.reserve(200 * (trajectory.size() + 1));  // a row is about 170 characters
  append_rows(trajectory, 0, trajectory.size(), text);
  return text;
}

PiecewiseContent history_csv_pieces(const Trajectory& trajectory) {
  const std::size_t rows = trajectory.size();
  return {std::max<std::size_t>(1, (rows + kPieceRows - 1) / kPieceRows),
          [&trajectory, rows](std::size_t piece, std::string& text) {
            append_rows(trajectory, piece * kPieceRows, std::min(rows, (piece + 1) * kPieceRows), text);
          }};
}

}  // namespace shipman
