#pragma once
/// @file
/// A table of an enum's values and the words a scene file spells them with, read both ways
/// (model/solver_options.cpp, shape/shape_function.cpp).

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace fascia {

template <class Enum, std::size_t N>
using EnumNames = std::array<std::pair<Enum, const char*>, N>;

/// The word of `value` in `names` ("unknown" if it has none).
template <class Enum, std::size_t N>
constexpr const char* name_in(const EnumNames<Enum, N>& names, Enum value) {
  for (const auto& [v, word] : names)
    if (v == value) return word;
  return "unknown";
}

/// The value whose word is `word`, if any.
template <class Enum, std::size_t N>
constexpr std::optional<Enum> value_in(const EnumNames<Enum, N>& names, std::string_view word) {
  for (const auto& [v, w] : names)
    if (word == w) return v;
  return std::nullopt;
}

}  // namespace fascia
