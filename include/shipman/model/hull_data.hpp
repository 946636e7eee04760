#pragma once
/// The registry of hull models: one alternative of HullData per `[model] type`. Each
/// alternative is a model's plain data with `kType`, the name the ship file gives it. A
/// model's behaviour is found from its data's type, by overloads in its own files (the
/// factory make_model, the validator, the ship-file reader, the report pages), so that
/// adding a model is its own files plus its line here (docs/architecture.md section 4.1).

#include <array>
#include <string_view>
#include <variant>

#include "shipman/model/abkowitz_data.hpp"
#include "shipman/model/mmg_parameters.hpp"

namespace shipman {

/// The hull models a ship file can select, in `[model] type`'s order (the first is the default).
using HullData = std::variant<AbkowitzData, MmgParameters>;

/// The `[model] type` names, in HullData's order.
inline constexpr auto kHullTypes = []<std::size_t... I>(std::index_sequence<I...>) {
  return std::array<std::string_view, sizeof...(I)>{std::variant_alternative_t<I, HullData>::kType...};
}(std::make_index_sequence<std::variant_size_v<HullData>>{});

/// The model data a `[model] type` names, default-constructed; false when no model has the name.
bool make_hull_data(std::string_view type, HullData& out);

/// The `[model] type` of `data`.
inline std::string_view hull_type(const HullData& data) {
  return std::visit([](const auto& d) { return std::decay_t<decltype(d)>::kType; }, data);
}

}  // namespace shipman
