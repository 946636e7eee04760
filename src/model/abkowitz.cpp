#include "shipman/model/abkowitz.hpp"

#include <cmath>

namespace shipman {

AbkowitzModel::AbkowitzModel(const Coefficients& c, double length, double approach_speed,
                             SpeedScaling scaling)
    : c_(c), length_(length), u0_(approach_speed), scaling_(scaling) {
  mass_det_ = c_[Coef::YVDOT] * c_[Coef::NRDOT] - c_[Coef::YRDOT] * c_[Coef::NVDOT];
}

Forces AbkowitzModel::forces(double du, double v, double r, double d) const {
  using enum Coef;
  const Coefficients& c = c_;
  const double v2 = v * v, r2 = r * r, d2 = d * d;
  Forces f;
  f.X = c[X0] + du * (c[XU] + du * (c[XUU] + du * c[XUUU])) +
        (c[XVV] * v2 + c[XRR] * r2 + c[XDD] * d2 + c[XVR] * v * r + c[XVD] * v * d +
         c[XRD] * r * d) +
        du * (c[XVVU] * v2 + c[XRRU] * r2 + c[XDDU] * d2 + c[XVRU] * v * r +
              c[XVDU] * v * d + c[XRDU] * r * d);
  f.Y = c[Y0] + du * (c[Y0U] + du * c[Y0UU]) +
        v * (c[YV] + c[YVVV] * v2 + c[YVRR] * r2 + c[YVDD] * d2 + du * (c[YVU] + du * c[YVUU])) +
        r * (c[YR] + c[YRRR] * r2 + c[YRVV] * v2 + c[YRDD] * d2 + du * (c[YRU] + du * c[YRUU])) +
        d * (c[YD] + c[YDDD] * d2 + c[YDVV] * v2 + c[YDRR] * r2 + du * (c[YDU] + du * c[YDUU])) +
        c[YVRD] * v * r * d;
  f.N = c[N0] + du * (c[N0U] + du * c[N0UU]) +
        v * (c[NV] + c[NVVV] * v2 + c[NVRR] * r2 + c[NVDD] * d2 + du * (c[NVU] + du * c[NVUU])) +
        r * (c[NR] + c[NRRR] * r2 + c[NRVV] * v2 + c[NRDD] * d2 + du * (c[NRU] + du * c[NRUU])) +
        d * (c[ND] + c[NDDD] * d2 + c[NDVV] * v2 + c[NDRR] * r2 + du * (c[NDU] + du * c[NDUU])) +
        c[NVRD] * v * r * d;
  return f;
}

std::array<double, 3> AbkowitzModel::accelerations(double u, double v, double r,
                                                   double delta) const {
  using enum Coef;
  // Reference speed of the non-dimensionalisation (docs/model.md section 2).
  const double ref = scaling_ == SpeedScaling::ForwardSpeed ? u : std::hypot(u, v);
  const double inv = 1.0 / ref;
  const Forces f = forces((u - u0_) * inv, v * inv, r * length_ * inv, delta);
  const double udot_nd = f.X / c_[XUDOT];
  const double vdot_nd = (c_[NRDOT] * f.Y - c_[YRDOT] * f.N) / mass_det_;
  const double rdot_nd = (c_[YVDOT] * f.N - c_[NVDOT] * f.Y) / mass_det_;
  const double scale = ref * ref / length_;
  return {udot_nd * scale, vdot_nd * scale, rdot_nd * scale / length_};
}

StateVector AbkowitzModel::rates(const StateVector& x, double delta) const {
  const auto a = accelerations(x[kU], x[kV], x[kR], delta);
  const auto p = pose_rates(x[kU], x[kV], x[kR], x[kPsi]);
  return {a[0], a[1], a[2], p[0], p[1], p[2]};
}

double AbkowitzModel::neutral_rudder() const {
  // Newton on g(delta) = f3(0, 0, 0, delta) from delta = 0; g is a cubic in delta.
  double d = 0;
  for (int i = 0; i < 50; ++i) {
    const double g = forces(0, 0, 0, d).N;
    const double h = 1e-7;
    const double dg = (forces(0, 0, 0, d + h).N - forces(0, 0, 0, d - h).N) / (2 * h);
    if (dg == 0) break;
    const double step = g / dg;
    d -= step;
    if (std::abs(step) < 1e-15) break;
  }
  return d;
}

std::optional<std::pair<double, double>> AbkowitzModel::straight_equilibrium() const {
  double v = 0, d = neutral_rudder();
  auto residual = [&](double vv, double dd) {
    const auto a = accelerations(u0_, vv, 0.0, dd);
    return std::array<double, 2>{a[1], a[2]};
  };
  for (int i = 0; i < 60; ++i) {
    const auto g = residual(v, d);
    const double hv = 1e-7 * u0_, hd = 1e-7;
    const auto gv = residual(v + hv, d), gd = residual(v, d + hd);
    const double a11 = (gv[0] - g[0]) / hv, a12 = (gd[0] - g[0]) / hd;
    const double a21 = (gv[1] - g[1]) / hv, a22 = (gd[1] - g[1]) / hd;
    const double det = a11 * a22 - a12 * a21;
    if (det == 0 || !std::isfinite(det)) return std::nullopt;
    const double dv = (g[0] * a22 - a12 * g[1]) / det, ddelta = (a11 * g[1] - a21 * g[0]) / det;
    v -= dv;
    d -= ddelta;
    if (std::abs(dv) < 1e-14 * u0_ && std::abs(ddelta) < 1e-14) return std::pair{v, d};
  }
  const auto g = residual(v, d);
  if (std::abs(g[0]) < 1e-12 && std::abs(g[1]) < 1e-12) return std::pair{v, d};
  return std::nullopt;
}

}  // namespace shipman
