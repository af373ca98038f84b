#pragma once
// The words of one settings enum (extract/words.hpp) against its values: every value's
// to_string parses back to it, and a word of no value is refused without touching the result.
#include <gtest/gtest.h>

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>

#include "keyscope/extract/words.hpp"

namespace keyscope::extract::testing {

// `values`: every value of the enum, in declaration order.
template <typename Enum>
void expect_words_round_trip(std::initializer_list<Enum> values) {
  ASSERT_EQ(words<Enum>().size(), values.size());
  std::size_t index = 0;
  for (const Enum value : values) {
    const std::string_view word = to_string(value);
    EXPECT_EQ(words<Enum>()[index++], word);
    // Start from another value, so that a parse that leaves `parsed` alone cannot pass.
    Enum parsed = value == *values.begin() ? *(values.end() - 1) : *values.begin();
    EXPECT_TRUE(parse(word, parsed)) << word;
    EXPECT_EQ(parsed, value) << word;
  }
  for (const std::string_view wrong : {std::string_view("no-such-word"), std::string_view(""),
                                       std::string_view(" ")}) {
    Enum unchanged = *values.begin();
    EXPECT_FALSE(parse(wrong, unchanged)) << '"' << wrong << '"';
    EXPECT_EQ(unchanged, *values.begin());
  }
  // Words are exact: a value's word with a capital or a trailing space names nothing.
  for (const Enum value : values) {
    std::string word(to_string(value));
    Enum unchanged = value;
    word[0] = static_cast<char>(word[0] - 'a' + 'A');
    EXPECT_FALSE(parse(word, unchanged)) << word;
    EXPECT_FALSE(parse(std::string(to_string(value)) + " ", unchanged)) << word;
    EXPECT_EQ(unchanged, value);
  }
}

}  // namespace keyscope::extract::testing
