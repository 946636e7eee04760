// The random numbers of Monte-Carlo studies (StudyRandom, shipman/study/study.hpp).

#include <cmath>

#include "shipman/core/units.hpp"
#include "shipman/study/study.hpp"

namespace shipman {
namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

StudyRandom::StudyRandom(std::uint64_t seed, std::uint64_t index)
    : engine_(splitmix64(seed + splitmix64(index))) {}

double StudyRandom::uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

double StudyRandom::normal() {
  const double u1 = static_cast<double>((engine_() >> 11) + 1) * 0x1.0p-53;  // (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * units::kPi * u2);
}

}  // namespace shipman
