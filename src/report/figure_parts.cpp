#include "report/figure_parts.hpp"

#include <cmath>
#include <fmt/format.h>

#include "shipman/core/units.hpp"

namespace shipman::figure_parts {

bool usable(const Trajectory& t) { return t.size() >= 2; }

std::string angle_text(double radians) {
  return fmt::format("{:g}°", std::round(units::deg(radians) * 10) / 10);
}

std::string subtitle_with(const PlotSettings& s, const std::string& extra) {
  if (s.subtitle.empty()) return extra;
  if (extra.empty()) return s.subtitle;
  return s.subtitle + "  —  " + extra;
}

double rudder_sign(const PlotSettings& s) { return s.convention == PlotConvention::StarboardPositive ? -1.0 : 1.0; }

std::string rudder_axis_sides(const PlotSettings& s) {
  return s.convention == PlotConvention::StarboardPositive ? "(← port | starboard →)" : "(← starboard | port →)";
}

std::string rudder_positive(const PlotSettings& s) {
  return s.convention == PlotConvention::StarboardPositive ? "rudder + to starboard" : "rudder + to port";
}

void state_convention(Figure& f, const PlotSettings& s) {
  f.convention = s.convention;
  f.convention_note = s.convention == PlotConvention::StarboardPositive
                          ? "Signs: rudder δ, heading ψ, yaw rate r and transfer + to starboard "
                            "(plot convention starboard-positive; the files keep rudder + to port)"
                          : "Signs: rudder δ + to port; heading ψ, yaw rate r and transfer + to starboard "
                            "(shipman's internal convention)";
}

PlotLine marker(std::string legend, double x, double y, const char* symbol, int color, double scale) {
  PlotLine m;
  m.legend = std::move(legend);
  if (std::isfinite(x) && std::isfinite(y)) {
    m.x = {x};
    m.y = {y};
  }
  m.color = color;
  m.draw_line = false;
  m.symbol = symbol;
  m.symbol_scale = scale;
  return m;
}

PlotLine legend_key(std::string legend, const char* symbol, int color, double scale) {
  PlotLine m = marker(std::move(legend), NAN, NAN, symbol, color, scale);
  return m;
}

}  // namespace shipman::figure_parts
