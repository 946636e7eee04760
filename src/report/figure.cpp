// The figure model: the palette and a figure's series (shipman/report/figure.hpp).

#include "shipman/report/figure.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

namespace shipman {

namespace {
std::vector<PlotColor> with_scale(std::vector<PlotColor> fixed) {
  // viridis (S. van der Walt and N. Smith, matplotlib's default colour map since 2.0) at
  // t = 0, 1/8, ..., 1, linear between; the scale runs over t = 0 to 0.9.
  static const PlotColor anchors[9] = {{68, 1, 84},    {72, 40, 120},  {62, 73, 137},  {49, 104, 142}, {38, 130, 142},
                                       {31, 158, 137}, {53, 183, 121}, {110, 206, 88}, {253, 231, 37}};
  for (int k = 0; k < kScaleColors; ++k) {
    const double t = 0.9 * k / (kScaleColors - 1) * 8;
    const int i = std::min(7, static_cast<int>(t));
    const double f = t - i;
    auto mix = [&](int a, int b) { return static_cast<int>(std::lround(a + f * (b - a))); };
    fixed.push_back({mix(anchors[i].r, anchors[i + 1].r), mix(anchors[i].g, anchors[i + 1].g), mix(anchors[i].b, anchors[i + 1].b)});
  }
  return fixed;
}
}  // namespace

int scale_color(double t) {
  if (!(t >= 0)) t = 0;
  if (t > 1) t = 1;
  return kScaleColor0 + static_cast<int>(std::lround(t * (kScaleColors - 1)));
}

int series_color(const PlotSettings& settings, std::size_t i) {
  return i < settings.series_colors.size() ? settings.series_colors[i] : series_color(i);
}

const std::vector<PlotColor>& plot_palette() {
  static const std::vector<PlotColor> palette = with_scale({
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
  });
  return palette;
}

const char* plot_convention_name(PlotConvention convention) {
  return name_of(convention).data();  // the table beside PlotConvention (a literal: NUL-terminated)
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
