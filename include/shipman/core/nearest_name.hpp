#pragma once
/// "Did you mean ...?": the nearest of a list of known names to a mistyped one, by
/// case-insensitive edit distance. Used by the ship-file and study loaders for keys and
/// by the CLI for subcommands, options and maneuver names.

#include <string>
#include <string_view>
#include <vector>

namespace shipman {

/// Case-insensitive Levenshtein distance.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// The nearest of `known` to `name`, or "" when none is near: within `max_distance` edits,
/// by default max(3, length / 3) (the loaders' rule for keys, which are long).
std::string nearest_name(std::string_view name, const std::vector<std::string>& known, std::size_t max_distance = 0);

/// " (did you mean \"X\"?)" for nearest_name(), or "".
std::string did_you_mean(std::string_view name, const std::vector<std::string>& known, std::size_t max_distance = 0);

/// The CLI's rule for short names (subcommands, options, maneuvers): max(1, length / 3)
/// edits, so that "foo" suggests nothing rather than "imo".
std::size_t short_name_distance(std::string_view name);

}  // namespace shipman
