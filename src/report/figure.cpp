// The figure model: the palette and a figure's series (shipman/report/figure.hpp).

#include "shipman/report/figure.hpp"

#include <fmt/format.h>

namespace shipman {

const std::vector<PlotColor>& plot_palette() {
  static const std::vector<PlotColor> palette = {
      {255, 255, 255},  // 0 background
      {0, 0, 0},        // 1 foreground
      {210, 210, 210},  // 2 grid
      {0, 114, 178},    // 3 blue
      {213, 94, 0},     // 4 vermillion
      {0, 158, 115},    // 5 bluish green
      {204, 121, 167},  // 6 reddish purple
      {230, 159, 0},    // 7 orange
      {86, 180, 233},   // 8 sky blue
      {120, 94, 60},    // 9 brown (in place of Okabe-Ito's yellow, too pale on white)
      {90, 90, 90},     // 10 reference lines
      {110, 110, 110},  // 11 annotation grey
  };
  return palette;
}

const char* plot_convention_name(PlotConvention convention) {
  return convention == PlotConvention::StarboardPositive ? "starboard-positive" : "internal";
}

int series_color(std::size_t i) { return kSeriesColor0 + static_cast<int>(i % kSeriesColors); }

std::string color_hex(int palette_index) {
  const auto& pal = plot_palette();
  const PlotColor c = pal.at(static_cast<std::size_t>(palette_index));
  return fmt::format("#{:02x}{:02x}{:02x}", c.r, c.g, c.b);
}

std::vector<const PlotLine*> Figure::series() const {
  std::vector<const PlotLine*> out;
  for (const PlotLine& l : lines)
    if (l.series) out.push_back(&l);
  return out;
}

}  // namespace shipman
