// Enums numbered 0, 1, 2, ...: the name of an enumerator from one table indexed by its value
// (instead of a switch that spells every case again), and the checks that one enum mirrors
// another (the wire's generated enums and the core's, value for value).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace duloc {

/// The number of enumerators of an enum whose last enumerator is `last`: the size its name
/// table must have (`static_assert(names.size() == enumCount(Enum::kLast))`).
template <typename Enum>
constexpr std::size_t enumCount(Enum last) {
  return static_cast<std::size_t>(last) + 1;
}

/// names[value], or `unknown` for a value outside the table (a number received or cast).
template <typename Enum, std::size_t N>
constexpr const char* enumName(Enum value, const std::array<const char*, N>& names,
                               const char* unknown) {
  const auto index = static_cast<std::size_t>(value);
  return index < N ? names[index] : unknown;
}

/// The enumerator named `name` in `names` (the inverse of enumName), nullopt for any other text.
template <typename Enum, std::size_t N>
std::optional<Enum> enumFromName(std::string_view name, const std::array<const char*, N>& names) {
  for (std::size_t i = 0; i < N; ++i) {
    if (name == names[i]) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

/// Whether two enumerators of different enums have the same value: one static_assert per
/// enumerator makes a mirror explicit, so that both cross by a cast.
template <typename A, typename B>
constexpr bool sameValue(A a, B b) {
  return static_cast<long long>(a) == static_cast<long long>(b);
}

}  // namespace duloc
