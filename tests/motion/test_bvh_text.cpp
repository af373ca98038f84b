// The BVH reader's lexical pieces (engine/src/motion/bvh_text.hpp): byte classes, keywords in
// any case, tokens quoted for messages, channel names, whole-token numbers, the plain-decimal
// fast path against fast_float, bit for bit, on generated decimals and on the real files, and
// the general path.
#include <gtest/gtest.h>

#include <fast_float/fast_float.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <system_error>

#include "bvh_test_util.hpp"
#include "bvh_text.hpp"

namespace km = keyscope::motion;
namespace kd = keyscope::motion::detail;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// parse_plain_decimal on the whole of `text`; nullptr when it leaves the text to fast_float.
const char* plain(const std::string& text, double& value) {
  return kd::parse_plain_decimal(text.data(), text.data() + text.size(), value);
}

TEST(BvhText, ByteClasses) {
  for (char c : {' ', '\t'}) EXPECT_TRUE(kd::is_blank(c) && kd::is_space(c) && !kd::is_line_end(c));
  for (char c : {'\n', '\r'}) EXPECT_TRUE(kd::is_line_end(c) && kd::is_space(c) && !kd::is_blank(c));
  for (char c : {'\0', '\x01', '\x1f', '\x7f'}) EXPECT_TRUE(kd::is_control(c)) << static_cast<int>(c);
  // Tab and line ends are text; bytes of UTF-8 names are too.
  for (char c : {'\t', '\n', '\r', ' ', 'a', '{', '\x80', '\xc3'}) EXPECT_FALSE(kd::is_control(c)) << static_cast<int>(c);
}

TEST(BvhText, KeywordsInAnyCase) {
  EXPECT_TRUE(kd::equals_ignoring_case("HIERARCHY", "hierarchy"));
  EXPECT_TRUE(kd::equals_ignoring_case("End", "eND"));
  EXPECT_FALSE(kd::equals_ignoring_case("ROOT", "ROOTS"));
  EXPECT_FALSE(kd::equals_ignoring_case("\xc3\x89t\xc3\xa9", "\xc3\xa9t\xc3\xa9"));  // ASCII letters only
  EXPECT_TRUE(kd::starts_with_ignoring_case("frames:10", "Frames"));
  EXPECT_FALSE(kd::starts_with_ignoring_case("Fram", "Frames"));
}

TEST(BvhText, TokensAreQuotedWithControlBytesEscapedAndLongOnesCut) {
  EXPECT_EQ(kd::quote_token("Hips"), "\"Hips\"");
  EXPECT_EQ(kd::quote_token(std::string("a\x01\x7f", 3)), "\"a\\x01\\x7f\"");
  EXPECT_EQ(kd::quote_token(std::string(41, 'x')), "\"" + std::string(40, 'x') + "...\"");
  EXPECT_EQ(kd::quote_token(std::string(40, 'x')), "\"" + std::string(40, 'x') + "\"");
  EXPECT_EQ(kd::found(""), "end of file");
  EXPECT_EQ(kd::found("}"), "\"}\"");
}

TEST(BvhText, ChannelNamesInAnyCase) {
  EXPECT_EQ(kd::channel_from_name("Xrotation"), km::ChannelType::Xrotation);
  EXPECT_EQ(kd::channel_from_name("zPOSITION"), km::ChannelType::Zposition);
  EXPECT_EQ(kd::channel_from_name("Yrotation"), km::ChannelType::Yrotation);
  EXPECT_FALSE(kd::channel_from_name("Rotation"));
  EXPECT_FALSE(kd::channel_from_name("Xrotation,"));
  EXPECT_FALSE(kd::channel_from_name(""));
}

TEST(BvhText, WholeTokenNumbers) {
  EXPECT_EQ(kd::whole_token_number("1.5"), 1.5);
  EXPECT_EQ(kd::whole_token_number("-0.25"), -0.25);
  EXPECT_EQ(kd::whole_token_number("+2"), 2.0);  // a leading '+', as some exporters print
  EXPECT_EQ(kd::whole_token_number("1e3"), 1000.0);
  EXPECT_EQ(kd::whole_token_number(".0083333"), 0.0083333);
  for (const char* bad : {"", "+", "+-2", "++2", "0x10", "1.5abc", "abc", "1,5"})
    EXPECT_FALSE(kd::whole_token_number(bad)) << '"' << bad << '"';
}

TEST(BvhText, PlainDecimalsAreFastFloatsValueBitForBit) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    // Up to 15 significant digits, up to 15 of them after the point, either sign.
    const int digits = 1 + static_cast<int>(rng() % 15);
    const int fraction = static_cast<int>(rng() % static_cast<unsigned>(digits + 1));
    std::string text = (rng() % 2 != 0) ? "-" : "";
    for (int d = 0; d < digits; ++d) {
      if (d == digits - fraction) text += '.';
      text += static_cast<char>('0' + rng() % 10);
    }
    double fast = 0.0;
    double expected = 0.0;
    const char* end = plain(text, fast);
    ASSERT_EQ(end, text.data() + text.size()) << text;
    const auto parsed = fast_float::from_chars(text.data(), text.data() + text.size(), expected);
    ASSERT_EQ(parsed.ec, std::errc()) << text;
    ASSERT_TRUE(same_bits(fast, expected)) << text;
  }
  double zero = 1.0;
  ASSERT_NE(plain("-0", zero), nullptr);
  EXPECT_TRUE(std::signbit(zero));  // -0 as fast_float gives it
}

TEST(BvhText, PlainDecimalStopsAtTheTokensEndAndLeavesTheRestToFastFloat) {
  double value = 0.0;
  const std::string row = "12.5 7";
  EXPECT_EQ(plain(row, value), row.data() + 4);
  EXPECT_EQ(value, 12.5);
  // Exponents, more than 15 digits, no digits at all: nullptr, value untouched.
  for (const std::string other : {"1e5", "2.5E-3", "1234567890123456", "0.1234567890123456", "-", ".", "abc", ""}) {
    value = 99.0;
    EXPECT_EQ(plain(other, value), nullptr) << '"' << other << '"';
    EXPECT_EQ(value, 99.0) << '"' << other << '"';
  }
}

TEST(BvhText, GeneralNumbersGoToFastFloat) {
  double value = 0.0;
  const std::string row = "2.5E-3 1";
  EXPECT_EQ(kd::parse_number(row.data(), row.data() + row.size(), value), row.data() + 6);
  EXPECT_EQ(value, 2.5e-3);
  const std::string long_mantissa = "0.12345678901234567";
  EXPECT_EQ(kd::parse_number(long_mantissa.data(), long_mantissa.data() + long_mantissa.size(), value),
            long_mantissa.data() + long_mantissa.size());
  EXPECT_EQ(value, 0.12345678901234567);
  const std::string word = "x1";
  value = 7.0;
  EXPECT_EQ(kd::parse_number(word.data(), word.data() + word.size(), value), nullptr);
  EXPECT_EQ(value, 7.0);
}

using km::testing::cmu_path;
using km::testing::file_text;
using km::testing::read_cmu;
using km::Clip;

class CmuDecimals : public ::testing::TestWithParam<const char*> {};

// The reader's own decimal fast path must give the same doubles as fast_float on every value
// of the real files (the writer's round trip, test_bvh_writer.cpp, would not notice if both sides
// agreed on a wrong one).
TEST_P(CmuDecimals, ReaderValuesEqualFastFloatOnEveryToken) {
  const std::string text = file_text(cmu_path(GetParam()));
  const Clip clip = read_cmu(GetParam());
  std::size_t at = text.find("Frame Time:");
  at = text.find('\n', at) + 1;
  std::size_t index = 0;
  const char* cursor = text.data() + at;
  const char* end = text.data() + text.size();
  while (cursor < end && index < clip.values.size()) {
    while (cursor < end && std::isspace(static_cast<unsigned char>(*cursor))) ++cursor;
    if (cursor == end) break;
    double expected = 0;
    const auto parsed = fast_float::from_chars(cursor, end, expected);
    ASSERT_EQ(parsed.ec, std::errc());
    ASSERT_EQ(clip.values[index], expected) << "value " << index << ": " << std::string(cursor, parsed.ptr);
    ASSERT_EQ(std::signbit(clip.values[index]), std::signbit(expected));
    cursor = parsed.ptr;
    ++index;
  }
  EXPECT_EQ(index, clip.values.size());
}

INSTANTIATE_TEST_SUITE_P(RealClips, CmuDecimals, ::testing::Values("01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"),
                         km::testing::real_clip_test_name);

}  // namespace
