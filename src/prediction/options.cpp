#include "shipman/prediction/options.hpp"

namespace shipman {

PredictionOptions classic_1965_options() {
  PredictionOptions o;
  o.integrator.kind = IntegratorKind::Classic;
  o.integrator.classic_step = 1.0;
  o.initial_rudder = InitialRudder::Neutral;  // computed, -N0/ND = 1.156 deg for the MARINER
  o.initial_condition = InitialCondition::NeutralRudder;  // the 1965 start: v = r = 0
  o.events = EventLocation::FirstSample;
  o.printed_distances = PrintedDistances::Truncated;
  return o;
}

}  // namespace shipman
