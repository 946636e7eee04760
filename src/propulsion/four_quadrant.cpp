// The four-quadrant propeller (docs/stopping.md section 2).
#include "shipman/propulsion/four_quadrant.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace shipman {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kSection = 0.7 * kPi;  // 0.7 pi: the blade section at 0.7 R, per n D

std::vector<double> blend(const std::vector<double>& a, const std::vector<double>& b, double f) {
  std::vector<double> out(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) out[k] = a[k] + f * (b[k] - a[k]);
  return out;
}
}  // namespace

const FourQuadrantSeries* FourQuadrantLibrary::find(const std::string& name) const {
  for (const auto& s : series)
    if (s.name == name) return &s;
  return nullptr;
}

std::optional<FourQuadrantCoefficients> at_pitch_ratio(const FourQuadrantSeries& s, double pitch_ratio) {
  const auto& pd = s.pitch_ratios;
  if (pd.empty() || !(pitch_ratio >= pd.front() && pitch_ratio <= pd.back())) return std::nullopt;
  std::size_t i = 0;
  while (i + 1 < pd.size() && pitch_ratio > pd[i + 1]) ++i;
  if (i + 1 == pd.size() || pitch_ratio == pd[i]) return s.coefficients[i];
  const double f = (pitch_ratio - pd[i]) / (pd[i + 1] - pd[i]);
  const auto& lo = s.coefficients[i];
  const auto& hi = s.coefficients[i + 1];
  return FourQuadrantCoefficients{blend(lo.ct_a, hi.ct_a, f), blend(lo.ct_b, hi.ct_b, f), blend(lo.cq_a, hi.cq_a, f),
                                  blend(lo.cq_b, hi.cq_b, f)};
}

double hydrodynamic_pitch_angle(double va, double n, double d) {
  const double tangential = kSection * n * d;
  if (va == 0 && tangential == 0) return 0;
  return std::atan2(va, tangential);
}

FourQuadrantPropeller::FourQuadrantPropeller(FourQuadrantCoefficients coefficients, double diameter)
    : c_(std::move(coefficients)), diameter_(diameter) {
  if (c_.ct_a.empty() || c_.ct_a.size() != c_.ct_b.size() || c_.cq_a.empty() || c_.cq_a.size() != c_.cq_b.size())
    throw std::invalid_argument("FourQuadrantPropeller: coefficient lists empty or of unequal length");
  if (!(diameter > 0)) throw std::invalid_argument("FourQuadrantPropeller: diameter must be > 0");
}

double FourQuadrantPropeller::series(const std::vector<double>& a, const std::vector<double>& b, double beta) {
  // cos(k beta), sin(k beta) by the angle-addition recurrence: one sincos per evaluation.
  const double c1 = std::cos(beta), s1 = std::sin(beta);
  double ck = 1, sk = 0, sum = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sum += a[k] * ck + b[k] * sk;
    const double next_c = ck * c1 - sk * s1;
    sk = sk * c1 + ck * s1;
    ck = next_c;
  }
  return sum;
}

double FourQuadrantPropeller::thrust_coefficient(double beta) const { return series(c_.ct_a, c_.ct_b, beta); }
double FourQuadrantPropeller::torque_coefficient(double beta) const { return series(c_.cq_a, c_.cq_b, beta); }

double FourQuadrantPropeller::thrust(double rho, double va, double n) const {
  const double vt = kSection * n * diameter_;
  const double dynamic = 0.5 * rho * (va * va + vt * vt) * kPi / 4 * diameter_ * diameter_;
  return thrust_coefficient(hydrodynamic_pitch_angle(va, n, diameter_)) * dynamic;
}

double FourQuadrantPropeller::torque(double rho, double va, double n) const {
  const double vt = kSection * n * diameter_;
  const double dynamic = 0.5 * rho * (va * va + vt * vt) * kPi / 4 * diameter_ * diameter_ * diameter_;
  return torque_coefficient(hydrodynamic_pitch_angle(va, n, diameter_)) * dynamic;
}

FourQuadrantPropeller::Load FourQuadrantPropeller::load(double rho, double va, double n) const {
  const double vt = kSection * n * diameter_;
  const double beta = hydrodynamic_pitch_angle(va, n, diameter_);
  const double dynamic = 0.5 * rho * (va * va + vt * vt) * kPi / 4 * diameter_ * diameter_;
  return {thrust_coefficient(beta) * dynamic, torque_coefficient(beta) * dynamic * diameter_, beta};
}

double FourQuadrantPropeller::kt(double j) const {
  return thrust_coefficient(std::atan2(j, kSection)) * kPi / 8 * (j * j + kSection * kSection);
}
double FourQuadrantPropeller::kq(double j) const {
  return torque_coefficient(std::atan2(j, kSection)) * kPi / 8 * (j * j + kSection * kSection);
}

}  // namespace shipman
