#pragma once
/// The names of shipman's enums as they are written in ship and study files, on the
/// command line and in results.json, read both ways. Each enum's table is an
/// `EnumNames<E>` specialisation beside the enum's declaration; every reader (ship-file
/// loader, study loader, CLI) and writer (results.json, reports) uses the functions here.
/// shipman/io/names.hpp includes every table.

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shipman {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

/// `EnumNames<E>::table`: every value of E with its name, in the order messages list them.
template <class E>
struct EnumNames;

/// The name of `value` ("" for a value not in the table: a bug).
template <class E>
constexpr std::string_view name_of(E value) {
  for (const auto& e : EnumNames<E>::table)
    if (e.value == value) return e.name;
  return "";
}

/// The value named `name`, or nothing.
template <class E>
constexpr std::optional<E> parse_name(std::string_view name) {
  for (const auto& e : EnumNames<E>::table)
    if (e.name == name) return e.value;
  return std::nullopt;
}

/// Every name of E, in table order (for "expected one of ..." and CLI choices).
template <class E>
std::vector<std::string> names_of() {
  std::vector<std::string> out;
  for (const auto& e : EnumNames<E>::table) out.emplace_back(e.name);
  return out;
}

}  // namespace shipman
