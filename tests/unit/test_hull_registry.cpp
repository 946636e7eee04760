// The registry of hull models (model/hull_data.hpp, docs/architecture.md section 5): every
// `[model] type` HullData holds is a name the ship file accepts, names the model data it
// makes, is what a file's type reads into, and gives the model of the same alternative; the
// file's error for an unknown type lists exactly the registered names.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <variant>

#include "shipman/core/errors.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/model/hull_model.hpp"

using namespace shipman;

namespace {

// Each model is the one its data makes, in the data's order.
static_assert(std::variant_size_v<HullModels> == std::variant_size_v<HullData>);
static_assert(std::is_same_v<std::variant_alternative_t<0, HullModels>, AbkowitzModel>);
static_assert(std::is_same_v<std::variant_alternative_t<1, HullModels>, MmgModel>);
static_assert(std::is_same_v<ModelOf<MmgParameters>, MmgModel>);

std::string text_of(const std::string& name) {
  std::ifstream in(std::string(SHIPMAN_SOURCE_DIR) + "/data/ships/" + name);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The index of the model alternative `hull` holds.
std::size_t model_index(const HullModel& hull) {
  return hull.visit([](const auto& m) {
    using M = std::decay_t<decltype(m)>;
    std::size_t found = std::variant_size_v<HullModels>;
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      ((std::is_same_v<M, std::variant_alternative_t<I, HullModels>> ? (found = I, 0) : 0), ...);
    }(std::make_index_sequence<std::variant_size_v<HullModels>>{});
    return found;
  });
}

}  // namespace

TEST(HullRegistry, EveryTypeNameMakesItsOwnAlternative) {
  ASSERT_EQ(kHullTypes.size(), std::variant_size_v<HullData>);
  EXPECT_EQ(kHullTypes.front(), "abkowitz");  // the default, as in 1965
  for (std::size_t i = 0; i < kHullTypes.size(); ++i) {
    HullData data;
    ASSERT_TRUE(make_hull_data(kHullTypes[i], data)) << kHullTypes[i];
    EXPECT_EQ(data.index(), i) << kHullTypes[i];
    EXPECT_EQ(hull_type(data), kHullTypes[i]);
    for (std::size_t j = 0; j < i; ++j) EXPECT_NE(kHullTypes[i], kHullTypes[j]) << "a type name registered twice";
  }
}

TEST(HullRegistry, AnUnknownTypeMakesNothing) {
  HullData data = MmgParameters{};
  EXPECT_FALSE(make_hull_data("MMG", data));  // names are exact, as the file's choice is
  EXPECT_FALSE(make_hull_data("", data));
  EXPECT_EQ(data.index(), 1u);  // left as it was
}

TEST(HullRegistry, EachBundledShipReadsIntoTheModelOfItsType) {
  for (const auto& [file, type] : {std::pair{"mariner.toml", "abkowitz"}, {"kvlcc2-model.toml", "mmg"},
                                   {"kvlcc2.toml", "mmg"}, {"esso-osaka.toml", "abkowitz"}}) {
    const ShipFile f = parse_ship_file(text_of(file), file);
    EXPECT_EQ(hull_type(f.ship.model), type) << file;
    const HullModel hull = hull_model(f.ship);
    EXPECT_EQ(model_index(hull), f.ship.model.index()) << file;
  }
}

TEST(HullRegistry, TheFilesErrorForAnUnknownTypeListsEveryRegisteredType) {
  std::string text = text_of("mariner.toml");
  const std::size_t at = text.find("[model]\n");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 8, "type = \"tanker\"\n");
  try {
    parse_ship_file(text, "ship.toml");
    FAIL() << "a type no model has was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("model.type"), std::string::npos) << what;
    EXPECT_NE(what.find("\"tanker\""), std::string::npos) << what;
    for (const std::string_view type : kHullTypes)
      EXPECT_NE(what.find("\"" + std::string(type) + "\""), std::string::npos) << type << " missing from: " << what;
  }
}
