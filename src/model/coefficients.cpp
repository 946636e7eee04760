#include "shipman/model/coefficients.hpp"

namespace shipman {
namespace {

constexpr std::array<std::string_view, kCoefficientCount> kNames = {
#define SHIPMAN_NAME(name, eq) #name,
    SHIPMAN_COEFFICIENTS(SHIPMAN_NAME)
#undef SHIPMAN_NAME
};
constexpr std::array<char, kCoefficientCount> kEquations = {
#define SHIPMAN_EQ(name, eq) eq,
    SHIPMAN_COEFFICIENTS(SHIPMAN_EQ)
#undef SHIPMAN_EQ
};

}  // namespace

std::string_view coefficient_name(Coef c) { return kNames[static_cast<std::size_t>(c)]; }
char coefficient_equation(Coef c) { return kEquations[static_cast<std::size_t>(c)]; }

std::array<std::vector<Coef>, 3> coefficients_by_equation() {
  std::array<std::vector<Coef>, 3> by_equation;
  for (std::size_t i = 0; i < kCoefficientCount; ++i) {
    const Coef c = static_cast<Coef>(i);
    const char e = coefficient_equation(c);
    by_equation[e == 'X' ? 0 : e == 'Y' ? 1 : 2].push_back(c);
  }
  return by_equation;
}

std::optional<Coef> coefficient_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kCoefficientCount; ++i)
    if (kNames[i] == name) return static_cast<Coef>(i);
  return std::nullopt;
}

}  // namespace shipman
