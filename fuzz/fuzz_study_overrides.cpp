// libFuzzer target: study overrides (docs/study.md section 2). The input is the inside
// of one case's `set = { ... }` table over the MARINER base ship: dotted and quoted keys,
// indices (`"maneuvers.zigzag[1].rudder_deg"`), quantities with units, values of every
// TOML type. The case is built and validated by the ship-file loader and validate(), and
// its work estimated (shipman/work_estimate.hpp); nothing runs. Bad input must end in
// shipman::InputError: any other exception, a crash or a sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "shipman/core/errors.hpp"
#include "shipman/study/study.hpp"
#include "shipman/work_estimate.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view set(reinterpret_cast<const char*>(data), size);
  if (set.find('\n') != std::string_view::npos) return -1;  // an inline table is one line
  const std::string text = "[study]\ntitle = \"fuzz\"\nbase = \"" SHIPMAN_SOURCE_DIR
                           "/data/ships/mariner.toml\"\n[maneuvers]\nturning_parameter_rudder_deg = [35]\n"
                           "imo = false\n[[case]]\nname = \"fuzz\"\nset = { " + std::string(set) + " }\n";
  try {
    const shipman::Study study = shipman::parse_study(text, "fuzz_overrides.toml", SHIPMAN_SOURCE_DIR);
    for (const auto& c : study.cases) (void)shipman::estimate_work(c.spec, c.options);
  } catch (const shipman::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
