// Reading the open-water curves between their points (docs/model.md section 6.5).
#include "shipman/propulsion/open_water.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cassert>

namespace shipman {

TabulatedCurve::TabulatedCurve(std::vector<double> x, std::vector<double> y,
                               Interpolation method)
    : x_(std::move(x)), y_(std::move(y)), method_(method) {
  assert(x_.size() == y_.size() && x_.size() >= 2);
  if (method_ == Interpolation::QuarticInJ2 && x_.size() >= 5) {
    // Unweighted least squares of y on 1, x^2, x^4, x^6, x^8 (QR, well enough
    // conditioned for the J range of propeller tables).
    const auto n = static_cast<Eigen::Index>(x_.size());
    Eigen::MatrixXd A(n, 5);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double s = x_[static_cast<std::size_t>(i)] * x_[static_cast<std::size_t>(i)];
      double p = 1;
      for (Eigen::Index k = 0; k < 5; ++k, p *= s) A(i, k) = p;
      b(i) = y_[static_cast<std::size_t>(i)];
    }
    const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
    poly_.assign(c.data(), c.data() + c.size());
  }
  if (method_ == Interpolation::NaturalSpline) {
    // Tridiagonal solve for the second derivatives, natural end conditions.
    const std::size_t n = x_.size();
    second_.assign(n, 0.0);
    std::vector<double> u(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const double sig = (x_[i] - x_[i - 1]) / (x_[i + 1] - x_[i - 1]);
      const double p = sig * second_[i - 1] + 2.0;
      second_[i] = (sig - 1.0) / p;
      const double dd = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]) -
                        (y_[i] - y_[i - 1]) / (x_[i] - x_[i - 1]);
      u[i] = (6.0 * dd / (x_[i + 1] - x_[i - 1]) - sig * u[i - 1]) / p;
    }
    second_[n - 1] = 0.0;
    for (std::size_t k = n - 1; k-- > 0;) second_[k] = second_[k] * second_[k + 1] + u[k];
  }
}

double TabulatedCurve::operator()(double x) const {
  const std::size_t n = x_.size();
  // Interval i with x_[i] <= x <= x_[i+1].
  std::size_t i = static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin());
  i = std::clamp<std::size_t>(i, 1, n - 1) - 1;
  auto lagrange = [&](std::size_t first, std::size_t count) {
    double sum = 0;
    for (std::size_t j = first; j < first + count; ++j) {
      double w = 1;
      for (std::size_t k = first; k < first + count; ++k)
        if (k != j) w *= (x - x_[k]) / (x_[j] - x_[k]);
      sum += w * y_[j];
    }
    return sum;
  };
  switch (method_) {
    case Interpolation::Linear: {
      const double s = (x - x_[i]) / (x_[i + 1] - x_[i]);
      return y_[i] + s * (y_[i + 1] - y_[i]);
    }
    case Interpolation::Lagrange3: {
      if (n < 3) break;
      // The three points nearest x.
      std::size_t first = (x - x_[i] < x_[i + 1] - x) ? (i == 0 ? 0 : i - 1) : i;
      first = std::min(first, n - 3);
      return lagrange(first, 3);
    }
    case Interpolation::Lagrange4: {
      if (n < 4) break;
      const std::size_t first = std::min(i == 0 ? 0 : i - 1, n - 4);
      return lagrange(first, 4);
    }
    case Interpolation::QuarticInJ2: {
      if (poly_.empty()) break;
      const double s = x * x;
      return poly_[0] + s * (poly_[1] + s * (poly_[2] + s * (poly_[3] + s * poly_[4])));
    }
    case Interpolation::NaturalSpline: {
      const double h = x_[i + 1] - x_[i];
      const double a = (x_[i + 1] - x) / h, b = (x - x_[i]) / h;
      return a * y_[i] + b * y_[i + 1] +
             ((a * a * a - a) * second_[i] + (b * b * b - b) * second_[i + 1]) * h * h / 6.0;
    }
  }
  const double s = (x - x_[i]) / (x_[i + 1] - x_[i]);
  return y_[i] + s * (y_[i + 1] - y_[i]);
}

OpenWaterModel::OpenWaterModel(const OpenWaterCurves& curves, Interpolation method)
    : kt(curves.J, curves.KT, method), kq(curves.J, curves.KQ, method) {}

}  // namespace shipman
