#pragma once
// The lexical pieces of BVH text that the reader (bvh_reader.cpp) is made of: byte classes,
// keywords in any case, how a token is quoted in a message, channel names and numbers. Not
// public: tests reach it with engine/src/motion on their include path. The byte classes and the
// plain decimal are inline, as they were inside the reader: the motion rows' loop runs on them.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

#include "keyscope/motion/clip.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#define KEYSCOPE_BVH_WIDE_ROWS 1
#endif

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

#if KEYSCOPE_BVH_WIDE_ROWS
// 16 zero bytes, then 16 0xFF: the 16 bytes from kTailMasks + n have their last n bytes set.
alignas(32) inline constexpr unsigned char kTailMasks[32] = {
    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,    0,
    0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
inline __m128i last_bytes_mask(unsigned count) {  // count 0 to 16
  return _mm_loadu_si128(reinterpret_cast<const __m128i*>(kTailMasks + count));
}

// The integer the 16 digit values of `digits` spell (one per byte, 0 to 9, the most significant
// first), with SSE2 multiply-adds: pairs, fours, eights, then one 64-bit step.
inline std::uint64_t value_of_16_digits(__m128i digits) {
  const __m128i zero = _mm_setzero_si128();
  const __m128i pairs_weights = _mm_set1_epi32(0x0001000A);      // 10, 1
  const __m128i fours_weights = _mm_set1_epi32(0x00010064);      // 100, 1
  const __m128i eights_weights = _mm_set1_epi32(0x00012710);     // 10000, 1
  const __m128i pairs = _mm_packs_epi32(_mm_madd_epi16(_mm_unpacklo_epi8(digits, zero), pairs_weights),
                                        _mm_madd_epi16(_mm_unpackhi_epi8(digits, zero), pairs_weights));
  const __m128i fours = _mm_madd_epi16(pairs, fours_weights);
  const __m128i eights = _mm_madd_epi16(_mm_packs_epi32(fours, fours), eights_weights);
  const auto both = static_cast<std::uint64_t>(_mm_cvtsi128_si64(eights));
  return (both & 0xFFFFFFFFULL) * 100000000ULL + (both >> 32);
}

// The value of a plain decimal token [first, last) whose shape the caller has checked: an
// optional '-' (`negative`), digits and at most one '.', `digit_count` digits (1 to 15) of which
// `fraction_digits` follow the point (`has_point`). Reads the 17 bytes before `last`, which the
// caller guarantees are inside the input. The two loads put the digits before and after the point
// side by side, right-aligned, without a branch on where the point is; below 10^15 < 2^53 the
// digits convert exactly and so does 10^fraction: one correctly rounded division, the double
// parse_plain_decimal gives.
inline double value_of_checked_decimal(const char* last, bool negative, bool has_point, unsigned digit_count,
                                       unsigned fraction_digits) {
  static constexpr double kPowersOfTen[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  const __m128i ending_here = _mm_loadu_si128(reinterpret_cast<const __m128i*>(last - 16));
  const __m128i one_earlier = _mm_loadu_si128(reinterpret_cast<const __m128i*>(last - 17));
  // After the point (or all of it, without one) from the first load, before it from the second.
  const __m128i from_first = last_bytes_mask(has_point ? fraction_digits : 16);
  const __m128i joined = _mm_or_si128(_mm_and_si128(from_first, ending_here), _mm_andnot_si128(from_first, one_earlier));
  const __m128i digits = _mm_and_si128(_mm_sub_epi8(joined, _mm_set1_epi8('0')), last_bytes_mask(digit_count));
  const double magnitude = static_cast<double>(static_cast<std::int64_t>(value_of_16_digits(digits))) / kPowersOfTen[fraction_digits];
  // The sign as a bit, not a branch: mocap rows mix signs at random.
  std::uint64_t bits = 0;
  std::memcpy(&bits, &magnitude, sizeof bits);
  bits |= static_cast<std::uint64_t>(negative) << 63;
  double value = 0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}
#endif

}  // namespace keyscope::motion::detail
