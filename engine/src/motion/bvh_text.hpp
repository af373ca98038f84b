#pragma once
// The lexical pieces of BVH text that the reader (bvh_reader.cpp) is made of: byte classes,
// keywords in any case, how a token is quoted in a message, channel names and numbers. Not
// public: tests reach it with engine/src/motion on their include path. The byte classes and the
// plain decimal are inline, as they were inside the reader: the motion rows' loop runs on them.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "keyscope/motion/clip.hpp"

namespace keyscope::motion::detail {

inline bool is_blank(char c) { return c == ' ' || c == '\t'; }
inline bool is_line_end(char c) { return c == '\n' || c == '\r'; }
inline bool is_space(char c) { return is_blank(c) || is_line_end(c); }
// Bytes that have no business in a text file: NUL and the other C0 controls except tab, LF and
// CR, and DEL. Bytes >= 0x80 (UTF-8) are fine in names.
inline bool is_control(char c) {
  const auto byte = static_cast<unsigned char>(c);
  return (byte < 0x20 && c != '\t' && c != '\n' && c != '\r') || byte == 0x7f;
}

inline char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

inline bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

inline bool starts_with_ignoring_case(std::string_view text, std::string_view prefix) {
  return text.size() >= prefix.size() && equals_ignoring_case(text.substr(0, prefix.size()), prefix);
}

// How a token is shown in a message: quoted, control bytes escaped, long tokens cut.
std::string quote_token(std::string_view token);
// What an "expected X, found Y" message says was found: the quoted token, or "end of file".
std::string found(std::string_view token);
// The channel a CHANNELS name (any case) stands for; nullopt for anything else.
std::optional<ChannelType> channel_from_name(std::string_view name);
// Parses the whole of `token` as a double (fast_float: locale-independent, correctly rounded).
// nullopt when the token is not entirely one number; hex floats are not numbers here.
// A leading '+' is accepted (some exporters print it); std::from_chars would refuse it.
std::optional<double> whole_token_number(std::string_view token);

// fast_float on [first, last): the end of the number, or nullptr when there is none. The motion
// rows' general path, for what parse_plain_decimal leaves (exponents, long mantissas). Out of
// line on purpose: inlined into the rows' loop it made the loop twice the size and the reading
// of 01_03 about 15% slower (BM_Parse01_03_KeyScope).
const char* parse_number(const char* first, const char* last, double& value);

// Clinger's fast path for the plain decimals motion rows are made of ("-17.3198", "0",
// ".0083333"): with at most 15 significant digits the digits form an integer below 2^53 and
// 10^fraction (fraction <= 22) is exact, so one IEEE division gives the correctly rounded value,
// the same double fast_float returns (tests/motion compares the two on every value of the CMU
// files). Returns the end of the number, or nullptr to leave the token to fast_float
// (exponents, long mantissas, anything unusual).
inline const char* parse_plain_decimal(const char* cursor, const char* end, double& value) {
  static constexpr double kPowersOfTen[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  const bool negative = cursor != end && *cursor == '-';
  if (negative) ++cursor;
  std::uint64_t digits_value = 0;  // unsigned: wraps harmlessly on absurdly long runs
  int digit_count = 0;
  int fraction_digits = 0;
  while (cursor != end && static_cast<unsigned>(*cursor - '0') < 10) {
    digits_value = digits_value * 10 + static_cast<unsigned>(*cursor - '0');
    ++digit_count;
    ++cursor;
  }
  if (cursor != end && *cursor == '.') {
    ++cursor;
    while (cursor != end && static_cast<unsigned>(*cursor - '0') < 10) {
      digits_value = digits_value * 10 + static_cast<unsigned>(*cursor - '0');
      ++digit_count;
      ++fraction_digits;
      ++cursor;
    }
  }
  if (digit_count == 0 || digit_count > 15 || fraction_digits > 22) return nullptr;
  if (cursor != end && (*cursor == 'e' || *cursor == 'E')) return nullptr;
  double result = static_cast<double>(digits_value);
  if (fraction_digits > 0) result /= kPowersOfTen[fraction_digits];
  value = negative ? -result : result;
  return cursor;
}

}  // namespace keyscope::motion::detail
