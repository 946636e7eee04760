#include "shipman/prediction/spec.hpp"

#include "shipman/core/units.hpp"

namespace shipman {

PredictionSpec standard_1965_spec() {
  PredictionSpec spec;
  for (int a = 5; a <= 40; a += 5) spec.turning_parameter_rudders.push_back(units::rad(a));
  spec.turning_circle_rudders = {units::rad(35.0)};
  spec.zigzags.push_back({units::rad(20.0), units::rad(20.0), -1, 550.0});
  spec.zigzags.push_back({units::rad(10.0), units::rad(10.0), -1, 550.0});
  spec.imo = true;
  spec.crash_stop = true;
  spec.pull_out_rudders = {units::rad(20.0), units::rad(-20.0)};
  ReverseSpiralSpec reverse;
  for (int k = -12; k <= 12; ++k) reverse.yaw_rates.push_back(units::rad(0.05 * k));
  spec.reverse_spiral = reverse;
  SpiralSpec spiral;
  spiral.dsm = {units::rad(25.0), units::rad(10.0), units::rad(-10.0), units::rad(-25.0)};
  spiral.dsmd = {units::rad(5.0), units::rad(1.0), units::rad(5.0)};
  spec.spiral = spiral;
  return spec;
}

}  // namespace shipman
