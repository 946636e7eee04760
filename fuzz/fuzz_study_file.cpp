// libFuzzer target: the study-file loader (docs/study.md), with the bundled examples'
// directory as the base for relative paths, so that inputs naming a base ship file
// (`base = "../../data/ships/mariner.toml"`) reach the override, grid and Monte-Carlo
// expansion. Bad input must end in shipman::InputError.
//
// The loader validates every case through the ship-file loader and the X fit, so a
// study of a million cases (the loader's limit) legitimately takes minutes. Inputs that
// ask for more than a few dozen cases are skipped before loading: the fuzzer is after
// crashes and wrong answers in parsing and expansion, which small studies reach as well.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <toml++/toml.h>

#include "shipman/core/errors.hpp"
#include "shipman/study/study.hpp"

namespace {

constexpr double kMaxCases = 64;

/// An upper bound of the number of cases `text` asks for; 0 when it is not TOML.
double cases_asked(std::string_view text) {
  toml::table root;
  try {
    root = toml::parse(text);
  } catch (const toml::parse_error&) {
    return 0;
  }
  double total = 1;
  if (const auto* cases = root["case"].as_array()) total += static_cast<double>(cases->size());
  if (const auto count = root["monte_carlo"]["count"].value<double>()) total += std::abs(*count);
  if (const auto* grid = root["grid"].as_array()) {
    double product = 1;
    for (const auto& axis : *grid) {
      const auto* t = axis.as_table();
      if (!t) continue;
      double n = 1;
      if (const auto* values = (*t)["values"].as_array()) n = static_cast<double>(values->size());
      const auto start = (*t)["start"].value<double>(), stop = (*t)["stop"].value<double>(),
                 step = (*t)["step"].value<double>();
      if (start && stop && step) n = std::max(n, *step == 0 ? INFINITY : std::abs(*stop - *start) / std::abs(*step) + 1);
      product *= std::max(n, 1.0);
    }
    total += product;
  }
  return std::isfinite(total) ? total : INFINITY;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (cases_asked(text) > kMaxCases) return -1;  // -1: not added to the corpus
  try {
    const shipman::Study study =
        shipman::parse_study(text, "fuzz_study.toml", SHIPMAN_SOURCE_DIR "/examples/power_plant");
    (void)study;
  } catch (const shipman::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
