// The coefficient set and its identifiers (docs/model.md sections 3.2 and 3.3).
#include "shipman/model/coefficients.hpp"

#include <algorithm>
#include <fmt/format.h>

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
constexpr std::string_view kLetters = "UVRD";

/// The monomials of the 65 identifiers, parsed once.
const std::array<Monomial, kCoefficientCount>& legacy_monomials() {
  static const std::array<Monomial, kCoefficientCount> table = [] {
    std::array<Monomial, kCoefficientCount> t{};
    for (std::size_t i = 0; i < kCoefficientCount; ++i) t[i] = *parse_identifier(kNames[i]).monomial;
    return t;
  }();
  return table;
}

}  // namespace

ParsedIdentifier parse_identifier(std::string_view id) {
  ParsedIdentifier out;
  if (id.empty() || (id[0] != 'X' && id[0] != 'Y' && id[0] != 'N')) {
    out.problem = "an identifier starts with its equation, X, Y or N";
    return out;
  }
  Monomial m;
  m.equation = id[0];
  std::string_view rest = id.substr(1);
  if (rest.size() == 4 && rest.ends_with("DOT")) {
    const char a = rest[0];
    const bool known = (m.equation == 'X' && a == 'U') || (m.equation != 'X' && (a == 'V' || a == 'R'));
    if (!known) {
      out.problem = fmt::format(
          "{} is not one of the five acceleration terms XUDOT, YVDOT, YRDOT, NVDOT, NRDOT (the surge is "
          "not coupled to sway and yaw through the mass matrix)",
          id);
      return out;
    }
    m.acceleration = a;
    out.monomial = m;
    return out;
  }
  if (rest.empty()) {
    out.problem = "the equation letter is followed by the variables of the monomial (U, V, R, D) or 0";
    return out;
  }
  if (rest[0] == '0') rest.remove_prefix(1);
  else if (rest.find('0') != std::string_view::npos) {
    out.problem = "0 (the constant term) may only follow the equation letter, as in Y0 or Y0U";
    return out;
  }
  const bool constant = rest.size() < id.size() - 1;
  for (const char ch : rest) {
    const std::size_t k = kLetters.find(ch);
    if (k == std::string_view::npos) {
      out.problem = fmt::format("'{}' is not a variable: U (du'), V (v'), R (r') or D (delta)", ch);
      return out;
    }
    if (constant && ch != 'U') {
      out.problem = "only U may follow the 0 of a constant term (Y0U, Y0UU); write the monomial without the 0";
      return out;
    }
    ++m.power[k];
  }
  const int limit = kMaxDegree + (m.power[0] > 0 ? 1 : 0);
  if (m.degree() > limit) {
    out.problem = fmt::format("degree {} is beyond the model's expansion: degree {} at most, {} with a factor U",
                              m.degree(), kMaxDegree, kMaxDegree + 1);
    return out;
  }
  out.monomial = m;
  return out;
}

std::string monomial_name(const Monomial& m) {
  if (const auto c = legacy_coefficient(m)) return std::string(coefficient_name(*c));
  std::string s(1, m.equation);
  if (m.is_mass_term()) return s + m.acceleration + "DOT";
  if (m.degree() == 0) return s + "0";
  for (const std::size_t k : {1, 2, 3, 0}) s.append(m.power[k], kLetters[k]);
  return s;
}

std::string monomial_text(const Monomial& m) {
  if (m.is_mass_term()) return "acceleration";
  std::string out;
  for (const std::size_t k : {0, 1, 2, 3}) {
    if (m.power[k] == 0) continue;
    if (!out.empty()) out += ' ';
    out += k == 0 ? "du'" : k == 1 ? "v'" : k == 2 ? "r'" : "delta";
    if (m.power[k] > 1) out += fmt::format("^{}", m.power[k]);
  }
  return out.empty() ? "1" : out;
}

double monomial_value(const Monomial& m, double du, double v, double r, double delta) {
  if (m.is_mass_term()) return 0;
  double x = 1;
  const double var[4] = {du, v, r, delta};
  for (std::size_t k = 0; k < kVariableCount; ++k)
    for (int i = 0; i < m.power[k]; ++i) x *= var[k];
  return x;
}

Monomial monomial_of(Coef c) { return legacy_monomials()[static_cast<std::size_t>(c)]; }

std::optional<Coef> legacy_coefficient(const Monomial& m) {
  const auto& t = legacy_monomials();
  for (std::size_t i = 0; i < kCoefficientCount; ++i)
    if (t[i] == m) return static_cast<Coef>(i);
  return std::nullopt;
}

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

double Coefficients::get(const Monomial& m) const {
  const auto it = std::lower_bound(terms_.begin(), terms_.end(), m,
                                   [](const Term& t, const Monomial& k) { return t.monomial < k; });
  return it != terms_.end() && it->monomial == m ? it->value : 0.0;
}

double& Coefficients::at(const Monomial& m) {
  auto it = std::lower_bound(terms_.begin(), terms_.end(), m,
                             [](const Term& t, const Monomial& k) { return t.monomial < k; });
  if (it == terms_.end() || !(it->monomial == m)) it = terms_.insert(it, Term{m, 0.0});
  return it->value;
}

bool Coefficients::has(const Monomial& m) const {
  return std::any_of(terms_.begin(), terms_.end(), [&](const Term& t) { return t.monomial == m; });
}

void Coefficients::erase(const Monomial& m) {
  std::erase_if(terms_, [&](const Term& t) { return t.monomial == m; });
}

std::array<std::vector<Monomial>, 3> Coefficients::report_columns() const {
  std::array<std::vector<Monomial>, 3> columns;
  const auto legacy = coefficients_by_equation();
  for (std::size_t e = 0; e < 3; ++e)
    for (const Coef c : legacy[e]) columns[e].push_back(monomial_of(c));
  for (const Term& t : terms_) {
    if (legacy_coefficient(t.monomial)) continue;
    columns[t.monomial.equation == 'X' ? 0 : t.monomial.equation == 'Y' ? 1 : 2].push_back(t.monomial);
  }
  return columns;
}

}  // namespace shipman
