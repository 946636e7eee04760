// libFuzzer target: the ship-file loader, and for files it accepts, the X fit and the
// stability (predict() with no maneuvers), which read the tables the loader let through.
// Bad input must end in shipman::InputError; any other exception, crash, sanitizer
// report or hang is a finding.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "shipman/core/errors.hpp"
#include "shipman/io/ship_file.hpp"
#include "shipman/prediction.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const shipman::ShipFile file = shipman::parse_ship_file(text, "fuzz.toml");
    const shipman::Prediction p = shipman::predict(file.ship, shipman::PredictionSpec{}, shipman::PredictionOptions{},
                                                   "fuzz.toml");
    (void)p;
  } catch (const shipman::InputError&) {
    // The expected answer to bad input.
  }
  return 0;
}
