#pragma once
// Helpers for the messages of the TOML loaders (ship file, study file); private to the
// library. Every message names what was found: `type_name` says it in words, `line_of`
// where, `suggestion` which known key was probably meant.

#include <optional>
#include <string>
#include <string_view>
#include <toml++/toml.h>
#include <vector>

namespace shipman::toml_text {

/// Case-insensitive Levenshtein distance (shipman/core/nearest_name.hpp).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// " (did you mean \"X\"?)" for the nearest of `known`, or "" when none is near.
std::string suggestion(std::string_view key, const std::vector<std::string>& known);

/// "the string \"x\"", "the integer 3", "an array", ...
std::string type_name(const toml::node& n);

/// "FILE:LINE: KEY: message" -> "KEY: message" (the location of a loader warning about a
/// table printed back and read again means nothing).
std::string strip_location(const std::string& w, const std::string& file);

/// A number node's value as a double, integers of any size included (toml++'s
/// value<double>() gives nothing for an integer beyond 2^53); nothing for another type.
inline std::optional<double> number_of(const toml::node& n) {
  if (const auto* i = n.as_integer()) return static_cast<double>(i->get());
  if (const auto* f = n.as_floating_point()) return f->get();
  return std::nullopt;
}

/// The line a node starts on.
int line_of(const toml::node& n);

}  // namespace shipman::toml_text
