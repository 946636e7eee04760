#include "shipman/model/hull_model.hpp"

namespace shipman {

HullModel hull_model(const ShipData& ship, const Coefficients& coefficients) {
  return std::visit([&](const auto& data) { return HullModel(make_model(data, ship, coefficients)); }, ship.model);
}

namespace {
// The coefficients a model's data hold; none for a model without Abkowitz coefficients.
const Coefficients& own_coefficients(const AbkowitzData& data) { return data.coefficients; }
template <class Data>
const Coefficients& own_coefficients(const Data&) {
  static const Coefficients none;
  return none;
}
}  // namespace

HullModel hull_model(const ShipData& ship) {
  return std::visit([&](const auto& data) { return HullModel(make_model(data, ship, own_coefficients(data))); },
                    ship.model);
}

namespace {
template <std::size_t I = 0>
bool make_alternative(std::string_view type, HullData& out) {
  if constexpr (I == std::variant_size_v<HullData>) {
    return false;
  } else {
    if (type != std::variant_alternative_t<I, HullData>::kType) return make_alternative<I + 1>(type, out);
    out.emplace<I>();
    return true;
  }
}
}  // namespace

bool make_hull_data(std::string_view type, HullData& out) { return make_alternative(type, out); }

}  // namespace shipman
