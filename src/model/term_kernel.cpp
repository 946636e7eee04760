// The right-hand side term by term (docs/model.md sections 3.2 and 3.3): the 1965 terms dense,
// any other sparse.
#include "shipman/model/term_kernel.hpp"

#include <algorithm>

namespace shipman {

TermKernel::TermKernel(const Coefficients& c, const std::function<bool(const Monomial&)>& keep) {
  // The 1965 monomials go to the factored kernel; for the others, the products of v', r',
  // delta they need, each from a lower one by one multiplication.
  std::vector<std::array<std::uint8_t, 3>> powers{{0, 0, 0}};
  auto product_index = [&](auto&& self, std::array<std::uint8_t, 3> p) -> std::uint16_t {
    for (std::size_t i = 0; i < powers.size(); ++i)
      if (powers[i] == p) return static_cast<std::uint16_t>(i);
    std::size_t k = 0;
    while (p[k] == 0) ++k;
    std::array<std::uint8_t, 3> parent = p;
    --parent[k];
    const std::uint16_t from = self(self, parent);
    powers.push_back(p);
    products_.push_back({static_cast<std::uint8_t>(from), static_cast<std::uint8_t>(k + 1)});
    return static_cast<std::uint16_t>(powers.size() - 1);
  };
  std::array<std::vector<CompiledTerm>, 6> groups;
  for (const Term& t : c.terms()) {
    if (t.monomial.is_mass_term() || t.value == 0) continue;  // a zero term adds nothing
    if (keep && !keep(t.monomial)) continue;
    if (const auto legacy = legacy_coefficient(t.monomial)) {
      dense_[static_cast<std::size_t>(*legacy)] = t.value;
      continue;
    }
    const auto& pw = t.monomial.power;
    const std::uint16_t q = product_index(product_index, {pw[1], pw[2], pw[3]});
    const int e = t.monomial.equation == 'X' ? 0 : t.monomial.equation == 'Y' ? 1 : 2;
    groups[2 * e + (pw[0] > 0 ? 1 : 0)].push_back({t.value, q, pw[0]});
    max_u_power_ = std::max(max_u_power_, pw[0]);
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    terms_.insert(terms_.end(), groups[g].begin(), groups[g].end());
    offsets_[g + 1] = static_cast<std::uint16_t>(terms_.size());
  }
}

// Every other monomial given: from the compiled list, each product of v', r', delta once.
Forces TermKernel::sparse(double du, double v, double r, double d) const {
  std::array<double, kMaxProducts> q;
  q[0] = 1;
  const double var[4] = {du, v, r, d};
  for (std::size_t i = 1; i < products_.size(); ++i) q[i] = q[products_[i].parent] * var[products_[i].variable];
  std::array<double, kMaxDegree + 2> pu;
  pu[0] = 1;
  for (std::size_t k = 1; k <= max_u_power_; ++k) pu[k] = pu[k - 1] * du;
  double f[3];
  const CompiledTerm* t = terms_.data();
  for (int e = 0; e < 3; ++e) {
    double plain = 0, with_u = 0;
    for (const CompiledTerm* end = terms_.data() + offsets_[2 * e + 1]; t != end; ++t) plain += t->value * q[t->product];
    for (const CompiledTerm* end = terms_.data() + offsets_[2 * e + 2]; t != end; ++t)
      with_u += t->value * pu[t->u_power] * q[t->product];
    f[e] = plain + with_u;
  }
  return {f[0], f[1], f[2]};
}

}  // namespace shipman
