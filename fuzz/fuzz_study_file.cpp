// libFuzzer target: the study-file loader (docs/study.md), with the bundled examples'
// directory as the base for relative paths, so that inputs naming a base ship file
// (`base = "../../data/ships/mariner.toml"`) reach the override, grid and Monte-Carlo
// expansion. Bad input must end in shipman::InputError.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shipman/core/errors.hpp"
#include "shipman/study/study.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const shipman::Study study =
        shipman::parse_study(text, "fuzz_study.toml", SHIPMAN_SOURCE_DIR "/examples/power_plant");
    (void)study;
  } catch (const shipman::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
