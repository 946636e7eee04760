#include "shipman/core/nearest_name.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>

namespace shipman {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string nearest_name(std::string_view name, const std::vector<std::string>& known, std::size_t max_distance) {
  std::string best;
  std::size_t best_d = (max_distance ? max_distance : std::max<std::size_t>(3, name.size() / 3)) + 1;
  for (const auto& k : known) {
    const std::size_t d = edit_distance(name, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  return best;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string>& known, std::size_t max_distance) {
  const std::string best = nearest_name(name, known, max_distance);
  return best.empty() ? std::string() : fmt::format(" (did you mean \"{}\"?)", best);
}

}  // namespace shipman

namespace shipman {
std::size_t short_name_distance(std::string_view name) { return std::max<std::size_t>(1, name.size() / 3); }
}  // namespace shipman
