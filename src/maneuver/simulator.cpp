// The simulator of the 3-DOF model (docs/model.md sections 5.1 and 5.2) and the divergence
// diagnosis's comparison (section 5.4).
#include "simulator_impl.hpp"

namespace shipman {

Witness Witness::falling_to(StateIndex index, double level) {
  Witness w([index, level](double, const State& x) { return level - x.vector()[index]; });
  w.exact_ = std::pair<std::size_t, double>{index, level};
  return w;
}

bool DivergenceCause::same_as(const DivergenceCause& o) const {
  if (what != o.what || equation != o.equation || terms.size() != o.terms.size()) return false;
  for (std::size_t i = 0; i < terms.size(); ++i)
    if (!(terms[i].monomial == o.terms[i].monomial)) return false;
  return true;
}

const char* outcome_name(Outcome outcome) { return name_of(outcome).data(); }  // a literal: NUL-terminated

template class BasicSimulator<HullDynamics>;

}  // namespace shipman
