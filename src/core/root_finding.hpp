#pragma once
/// Bracketed roots for the engine's solvers (private): Boost.Math's TOMS 748 (Alefeld,
/// Potra and Shi 1995, `boost::math::tools::toms748_solve`) with one tolerance and one
/// bound on the work, so that every solver states the same precision and says the same
/// way that it could not finish. The scans that find a bracket stay with each solver. Its
/// users: the crossings of docs/model.md section 5.3, the approach revolutions n0 of
/// docs/stopping.md section 3.

#include <boost/math/tools/roots.hpp>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace shipman {

/// The tolerance of every bracketed root: `eps_tolerance<double>(kRootBits)` stops when
/// |hi - lo| <= 4 eps min(|lo|, |hi|), about 8.9e-16 relative (Boost's floor for a
/// double), tighter than the hand-written loops it replaced (the self-propulsion
/// revolutions' bisection to 1e-14 relative, the event crossings' to 1e-10 s).
inline constexpr unsigned kRootBits = std::numeric_limits<double>::digits;

/// Evaluations of f allowed to one root. TOMS 748 halves the bracket at least once in
/// every 4 evaluations (it bisects when its interpolation steps do not), so 200 take a
/// bracket 2^50 times wider than the tolerance to it; the solvers' brackets (one step of
/// a scan, one sample interval) need about 10.
inline constexpr std::uintmax_t kRootMaxEvaluations = 200;

/// The two ends of a root's final bracket, lo <= hi; f changes sign between them (or is
/// zero at both when lo == hi).
struct RootBracket {
  double lo = 0, hi = 0;
  double mid() const { return 0.5 * (lo + hi); }
};

/// The bracket of a root of f in [a, b], a < b, with fa = f(a) and fb = f(b) of opposite
/// signs or one of them zero, narrowed to kRootBits by TOMS 748, or by Boost.Math's
/// bisection when fa or fb is infinite (TOMS 748 interpolates the values; bisection needs
/// only their signs: a residual divided by an advance ratio J = 0 is infinite there). The
/// end that keeps fa's sign is `lo`, fb's `hi`. Nothing when kRootMaxEvaluations
/// evaluations do not reach the tolerance, or when TOMS 748 meets a value of f that is
/// not finite (the caller reports that, as a problem or a status, in its own terms). A
/// bracket without a sign change is a bug of the caller: Boost.Math throws
/// std::domain_error (TOMS 748) or boost::math::evaluation_error (bisection).
template <class F>
std::optional<RootBracket> bracketed_root(const F& f, double a, double b, double fa, double fb) {
  boost::math::tools::eps_tolerance<double> tolerance(kRootBits);
  std::uintmax_t evaluations = kRootMaxEvaluations;
  if (!std::isfinite(fa) || !std::isfinite(fb)) {
    const auto [lo, hi] = boost::math::tools::bisect(f, a, b, tolerance, evaluations);
    if (!(lo == hi || tolerance(lo, hi))) return std::nullopt;
    return RootBracket{lo, hi};
  }
  bool finite = true;
  // A value that is not finite ends the search at once (as a zero does) and is reported.
  auto g = [&](double x) {
    const double y = f(x);
    if (std::isfinite(y)) return y;
    finite = false;
    return 0.0;
  };
  const auto [lo, hi] = boost::math::tools::toms748_solve(g, a, b, fa, fb, tolerance, evaluations);
  if (!finite || !(lo == hi || tolerance(lo, hi))) return std::nullopt;
  return RootBracket{lo, hi};
}

}  // namespace shipman
