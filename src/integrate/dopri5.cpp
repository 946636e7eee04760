#include "shipman/integrate/dopri5.hpp"

#include <boost/numeric/odeint.hpp>

namespace shipman {

namespace odeint = boost::numeric::odeint;

struct DenseDopri5::Impl {
  using Stepper = odeint::runge_kutta_dopri5<StateVector>;
  using Dense = odeint::result_of::make_dense_output<Stepper>::type;
  Dense dense;
  Impl(double abs_tol, double rel_tol, double max_step)
      : dense(odeint::make_dense_output(abs_tol, rel_tol, max_step, Stepper())) {}
};

DenseDopri5::DenseDopri5(double abs_tol, double rel_tol, double max_step)
    : impl_(std::make_unique<Impl>(abs_tol, rel_tol, max_step)) {}
DenseDopri5::~DenseDopri5() = default;
DenseDopri5::DenseDopri5(DenseDopri5&&) noexcept = default;
DenseDopri5& DenseDopri5::operator=(DenseDopri5&&) noexcept = default;

void DenseDopri5::initialize(const StateVector& x, double t, double dt) {
  impl_->dense.initialize(x, t, dt);
}

std::pair<double, double> DenseDopri5::do_step(const System& f) {
  return impl_->dense.do_step(f);
}

StateVector DenseDopri5::state_at(double t) const {
  StateVector x{};
  impl_->dense.calc_state(t, x);
  return x;
}

const StateVector& DenseDopri5::current_state() const { return impl_->dense.current_state(); }
double DenseDopri5::current_time() const { return impl_->dense.current_time(); }
double DenseDopri5::current_time_step() const { return impl_->dense.current_time_step(); }

}  // namespace shipman
