#pragma once
/// The hull model a prediction simulates, one per HullData alternative (model/hull_data.hpp):
/// the Abkowitz expansion (model/abkowitz.hpp), the MMG standard method (model/mmg.hpp), ...
/// chosen by the ship file's `[model] type`. The simulator, the maneuvers and the analyses
/// see only this: one maneuver layer for every model, with no list of the models in it.

#include <array>
#include <optional>
#include <type_traits>
#include <utility>
#include <variant>

#include "shipman/model/abkowitz.hpp"
#include "shipman/model/hull_data.hpp"
#include "shipman/model/mmg.hpp"
#include "shipman/model/ship.hpp"

namespace shipman {

/// The model a `Data` makes: the type of its make_model (declared beside the model).
template <class Data>
using ModelOf = decltype(make_model(std::declval<const Data&>(), std::declval<const ShipData&>(),
                                    std::declval<const Coefficients&>()));

namespace hull_model_detail {
template <class Variant>
struct ModelsOf;
template <class... Data>
struct ModelsOf<std::variant<Data...>> {
  using type = std::variant<ModelOf<Data>...>;
};
}  // namespace hull_model_detail

/// One model of each registered kind, in HullData's order.
using HullModels = typename hull_model_detail::ModelsOf<HullData>::type;

class HullModel {
  // First: the members below deduce their return types from it.
  template <std::size_t I, class F>
  decltype(auto) dispatch(F& f) const {
    if constexpr (I + 1 == std::variant_size_v<HullModels>) {
      return f(*std::get_if<I>(&model_));
    } else {
      if (model_.index() == I) return f(*std::get_if<I>(&model_));
      return dispatch<I + 1>(f);
    }
  }


 public:
  template <class Model, class = std::enable_if_t<!std::is_same_v<std::decay_t<Model>, HullModel>>>
  HullModel(Model model) : model_(std::move(model)) {}  // NOLINT: implicit by design

  /// `f(model)` on the model in use. The models are few: an index test per model, which is
  /// what the right-hand side's hot loop wants (a std::visit jump table is no faster here).
  template <class F>
  decltype(auto) visit(F&& f) const {
    return dispatch<0>(f);
  }
  /// The model if it is an `M`, else nullptr: for a model's own code and tests.
  template <class M>
  const M* get_if() const {
    return std::get_if<M>(&model_);
  }

  /// udot, vdot, rdot at body velocities u, v [m/s], r [rad/s] and rudder `delta` [rad].
  std::array<double, 3> accelerations(double u, double v, double r, double delta) const {
    return visit([&](const auto& m) { return m.accelerations(u, v, r, delta); });
  }
  StateVector rates(const StateVector& x, double delta) const {
    return visit([&](const auto& m) { return m.rates(x, delta); });
  }
  double length() const { return visit([](const auto& m) { return m.length(); }); }
  double approach_speed() const { return visit([](const auto& m) { return m.approach_speed(); }); }
  double neutral_rudder() const { return visit([](const auto& m) { return m.neutral_rudder(); }); }
  std::optional<std::pair<double, double>> straight_equilibrium() const {
    return visit([](const auto& m) { return m.straight_equilibrium(); });
  }
  /// The propeller revolutions on the approach course [rev/s]: the thrust polynomial's n0
  /// or the MMG n_P; 0 when the model has none.
  double approach_revolutions() const { return visit([](const auto& m) { return m.approach_revolutions(); }); }
  /// The linear derivatives for the linear stability (docs/model.md section 7).
  Coefficients linear_derivatives() const { return visit([](const auto& m) { return m.linear_derivatives(); }); }

 private:
  HullModels model_;
};

/// The model of `ship`: its data's make_model, with `coefficients` for an Abkowitz ship (the
/// ship's, or those of a prediction with the fitted X terms in place).
HullModel hull_model(const ShipData& ship, const Coefficients& coefficients);
/// The model of `ship` with its own data as read.
HullModel hull_model(const ShipData& ship);

}  // namespace shipman
