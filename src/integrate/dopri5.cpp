// Dormand-Prince 5(4) with dense output, by Boost.Odeint (docs/model.md section 5.2).
#include "shipman/integrate/dopri5.hpp"

#include <boost/numeric/odeint.hpp>

namespace shipman {

namespace odeint = boost::numeric::odeint;

template <std::size_t N>
struct BasicDenseDopri5<N>::Impl {
  using Stepper = odeint::runge_kutta_dopri5<Vector>;
  using Dense = typename odeint::result_of::make_dense_output<Stepper>::type;
  Dense dense;
  Impl(double abs_tol, double rel_tol, double max_step)
      : dense(odeint::make_dense_output(abs_tol, rel_tol, max_step, Stepper())) {}
};

template <std::size_t N>
BasicDenseDopri5<N>::BasicDenseDopri5(double abs_tol, double rel_tol, double max_step)
    : impl_(std::make_unique<Impl>(abs_tol, rel_tol, max_step)) {}
template <std::size_t N>
BasicDenseDopri5<N>::~BasicDenseDopri5() = default;
template <std::size_t N>
BasicDenseDopri5<N>::BasicDenseDopri5(BasicDenseDopri5&&) noexcept = default;
template <std::size_t N>
BasicDenseDopri5<N>& BasicDenseDopri5<N>::operator=(BasicDenseDopri5&&) noexcept = default;

template <std::size_t N>
void BasicDenseDopri5<N>::initialize(const Vector& x, double t, double dt) {
  impl_->dense.initialize(x, t, dt);
}

template <std::size_t N>
std::pair<double, double> BasicDenseDopri5<N>::do_step(const System& f) {
  return impl_->dense.do_step(f);
}

template <std::size_t N>
typename BasicDenseDopri5<N>::Vector BasicDenseDopri5<N>::state_at(double t) const {
  Vector x{};
  impl_->dense.calc_state(t, x);
  return x;
}

template <std::size_t N>
const typename BasicDenseDopri5<N>::Vector& BasicDenseDopri5<N>::current_state() const {
  return impl_->dense.current_state();
}
template <std::size_t N>
double BasicDenseDopri5<N>::current_time() const {
  return impl_->dense.current_time();
}
template <std::size_t N>
double BasicDenseDopri5<N>::current_time_step() const {
  return impl_->dense.current_time_step();
}

template class BasicDenseDopri5<6>;
template class BasicDenseDopri5<8>;

}  // namespace shipman
