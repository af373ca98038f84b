#pragma once
// The words of the settings enums (Settings' enums, Interpolation, LeadingTPose), each list kept
// once next to its enum: to_string, parse, the CLI's flags and the JSON's settings fields all
// read it, so a word cannot differ between them.

#include <cstddef>
#include <span>
#include <string_view>

namespace keyscope::extract {

// Every value's word, in the enum's declaration order (value i has word i; the first value is
// the default). Specialised next to each enum; other types have no words.
template <typename Enum>
std::span<const std::string_view> words() = delete;

// The word of `value`: what to_string(value) returns for each settings enum.
template <typename Enum>
std::string_view word_of(Enum value) {
  const std::span<const std::string_view> list = words<Enum>();
  const auto index = static_cast<std::size_t>(value);
  return index < list.size() ? list[index] : "?";
}

// The value whose word is `word` into `out`; false (out unchanged) for any other word.
template <typename Enum>
bool parse(std::string_view word, Enum& out) {
  const std::span<const std::string_view> list = words<Enum>();
  for (std::size_t i = 0; i < list.size(); ++i)
    if (list[i] == word) {
      out = static_cast<Enum>(i);
      return true;
    }
  return false;
}

}  // namespace keyscope::extract
