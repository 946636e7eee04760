#pragma once
/// The non-dimensional coefficients of the Abkowitz model, by the identifiers of
/// docs/model.md section 3 (one monomial coefficient per term; rigid-body terms included).
/// Values are stored as plain non-dimensional numbers (840e-5, not 840).

#include <array>
#include <vector>
#include <cstddef>
#include <optional>
#include <string_view>

namespace shipman {

// X(identifier, equation): every coefficient shipman knows, in the order printed.
#define SHIPMAN_COEFFICIENTS(X)                                                     \
  X(XUDOT, 'X') X(X0, 'X') X(XU, 'X') X(XUU, 'X') X(XUUU, 'X') X(XVV, 'X')        \
  X(XRR, 'X') X(XDD, 'X') X(XVR, 'X') X(XVD, 'X') X(XRD, 'X') X(XVVU, 'X')        \
  X(XRRU, 'X') X(XDDU, 'X') X(XVRU, 'X') X(XVDU, 'X') X(XRDU, 'X')                \
  X(YVDOT, 'Y') X(YRDOT, 'Y') X(Y0, 'Y') X(Y0U, 'Y') X(Y0UU, 'Y') X(YV, 'Y')      \
  X(YVVV, 'Y') X(YVRR, 'Y') X(YVDD, 'Y') X(YVU, 'Y') X(YVUU, 'Y') X(YR, 'Y')      \
  X(YRRR, 'Y') X(YRVV, 'Y') X(YRDD, 'Y') X(YRU, 'Y') X(YRUU, 'Y') X(YD, 'Y')      \
  X(YDDD, 'Y') X(YDVV, 'Y') X(YDRR, 'Y') X(YDU, 'Y') X(YDUU, 'Y') X(YVRD, 'Y')    \
  X(NVDOT, 'N') X(NRDOT, 'N') X(N0, 'N') X(N0U, 'N') X(N0UU, 'N') X(NV, 'N')      \
  X(NVVV, 'N') X(NVRR, 'N') X(NVDD, 'N') X(NVU, 'N') X(NVUU, 'N') X(NR, 'N')      \
  X(NRRR, 'N') X(NRVV, 'N') X(NRDD, 'N') X(NRU, 'N') X(NRUU, 'N') X(ND, 'N')      \
  X(NDDD, 'N') X(NDVV, 'N') X(NDRR, 'N') X(NDU, 'N') X(NDUU, 'N') X(NVRD, 'N')

/// Identifier of one coefficient.
enum class Coef : std::size_t {
#define SHIPMAN_ENUM(name, eq) name,
  SHIPMAN_COEFFICIENTS(SHIPMAN_ENUM)
#undef SHIPMAN_ENUM
  kCount
};
inline constexpr std::size_t kCoefficientCount = static_cast<std::size_t>(Coef::kCount);

/// The identifier as written in the report and the ship file ("YVVV").
std::string_view coefficient_name(Coef c);
/// Which equation the coefficient belongs to: 'X', 'Y' or 'N'.
char coefficient_equation(Coef c);
/// The coefficients of the X, Y and N equations ([0], [1], [2]), each in declaration order.
std::array<std::vector<Coef>, 3> coefficients_by_equation();
/// The coefficient with that identifier, or nothing.
std::optional<Coef> coefficient_from_name(std::string_view name);

/// A full coefficient set; a coefficient that is not given is 0 (docs/model.md section 3).
struct Coefficients {
  std::array<double, kCoefficientCount> value{};
  double& operator[](Coef c) { return value[static_cast<std::size_t>(c)]; }
  double operator[](Coef c) const { return value[static_cast<std::size_t>(c)]; }
};

}  // namespace shipman
