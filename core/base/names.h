// The words of a setting that is one of a few: one table per mode, {word, value} in the order the
// words are listed to the user, read and written only through these functions. Every mode of the
// project (a config's choices, an outcome, a sweep's kind, a recipe) is named this way.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sdnav::base {

template <class Mode, std::size_t N>
using NameTable = std::array<std::pair<std::string_view, Mode>, N>;

// The word of `mode`; a mode missing from its table is a programming error.
template <class Mode, std::size_t N>
std::string_view name_of(const NameTable<Mode, N>& names, Mode mode) {
  for (const auto& [name, m] : names)
    if (m == mode) return name;
  throw std::logic_error("a mode is missing from its table of names");
}

// The mode whose word is `text`, or nothing.
template <class Mode, std::size_t N>
std::optional<Mode> mode_named(const NameTable<Mode, N>& names, std::string_view text) {
  for (const auto& [name, m] : names)
    if (name == text) return m;
  return std::nullopt;
}

// Every word, in the table's order (for CLI11's IsMember and loops over the modes).
template <class Mode, std::size_t N>
std::vector<std::string> words_of(const NameTable<Mode, N>& names) {
  std::vector<std::string> out;
  for (const auto& [name, m] : names) out.emplace_back(name);
  return out;
}

// Every word, each in `quote`s, between `separator`s and `last` before the final one:
// joined_names(t, ", ", " or ") is "paper, linear or potential".
template <class Mode, std::size_t N>
std::string joined_names(const NameTable<Mode, N>& names, std::string_view separator, std::string_view last,
                         std::string_view quote = "") {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    out.append(i == 0 ? "" : i + 1 == N ? last : separator);
    out.append(quote).append(names[i].first).append(quote);
  }
  return out;
}

}  // namespace sdnav::base
