// The motion rows' fast paths against the byte-by-byte reading (bvh_reader_detail.hpp): the
// SSE2 rows of read_bvh and its two-thread split (forced here on small inputs) must give the
// same values bit for bit, the same warnings and the same error (code, message, line, column,
// frame, channel) as every row read byte by byte: on the CMU clips, on generated rows of every
// number form and line end, and on those rows mutated, cut and miscounted.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "bvh_reader_detail.hpp"
#include "bvh_test_util.hpp"

namespace km = keyscope::motion;
namespace kd = keyscope::motion::detail;

namespace {

const kd::RowReading kTwoThreadsAlways{true, 0};

void expect_same_diagnostic(const km::Diagnostic& a, const km::Diagnostic& b) {
  EXPECT_EQ(a.file, b.file);
  EXPECT_EQ(a.line, b.line);
  EXPECT_EQ(a.column, b.column);
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_EQ(a.channel, b.channel);
  EXPECT_EQ(a.message, b.message);
}

// `fast` and `reference` read the same: error or clip, warnings, every value bit for bit.
void expect_same_reading(const km::BvhReadResult& fast, const km::BvhReadResult& reference, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_EQ(fast.ok(), reference.ok()) << (reference.error ? reference.error->to_string("reference") : "")
                                       << (fast.error ? fast.error->to_string("fast") : "");
  if (reference.error) {
    ASSERT_TRUE(fast.error.has_value());
    EXPECT_EQ(fast.error->code, reference.error->code);
    expect_same_diagnostic(*fast.error, *reference.error);
  }
  ASSERT_EQ(fast.warnings.size(), reference.warnings.size());
  for (std::size_t i = 0; i < fast.warnings.size(); ++i) {
    EXPECT_EQ(fast.warnings[i].code, reference.warnings[i].code);
    expect_same_diagnostic(fast.warnings[i], reference.warnings[i]);
  }
  if (!reference.ok()) return;
  EXPECT_EQ(fast.clip->frame_count, reference.clip->frame_count);
  ASSERT_EQ(fast.clip->values.size(), reference.clip->values.size());
  for (std::size_t i = 0; i < fast.clip->values.size(); ++i)
    if (std::memcmp(&fast.clip->values[i], &reference.clip->values[i], sizeof(double)) != 0) {
      ADD_FAILURE() << "value " << i << " of " << fast.clip->values.size() << ": " << fast.clip->values[i] << " against "
                    << reference.clip->values[i];
      break;
    }
}

// read_bvh and the forced two-thread path against the byte-by-byte reading.
void expect_paths_agree(const std::string& text, const std::string& what, const km::BvhLimits& limits = {}) {
  const km::BvhReadResult reference = kd::read_bvh_byte_by_byte(text, "paths.bvh", limits);
  expect_same_reading(km::read_bvh(text, "paths.bvh", limits), reference, what + " (read_bvh)");
  expect_same_reading(kd::read_bvh_with(text, "paths.bvh", limits, kTwoThreadsAlways), reference, what + " (two threads)");
}

std::string header(int joints, int frames) {
  std::string text = "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (int j = 1; j < joints; ++j)
    text += "  JOINT J" + std::to_string(j) + "\n  {\n    OFFSET 1 0 0\n    CHANNELS 3 Zrotation Xrotation Yrotation\n";
  text += "  End Site\n  {\n    OFFSET 0 1 0\n  }\n";
  for (int j = 1; j < joints; ++j) text += "  }\n";
  text += "}\nMOTION\nFrames: " + std::to_string(frames) + "\nFrame Time: 0.0083333\n";
  return text;
}

// A number in one of the forms exporters write, mostly plain decimals.
std::string number(std::mt19937_64& rng) {
  const auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
  const std::string sign = pick(2) == 0 ? "-" : "";
  std::string digits;
  for (int i = 0, n = 1 + pick(4); i < n; ++i) digits += static_cast<char>('0' + pick(10));
  std::string fraction;
  for (int i = 0, n = pick(9); i < n; ++i) fraction += static_cast<char>('0' + pick(10));
  std::string text = sign;
  switch (pick(16)) {
    case 0: text += digits; break;  // "-17"
    case 1: text += '.'; text += fraction.empty() ? "5" : fraction; break;  // "-.25"
    case 2: text += digits; text += '.'; break;  // "3."
    case 3: text += digits; text += '.'; text += fraction; text += "e-"; text += std::to_string(pick(30)); break;
    case 4: text = "+"; text += digits; text += '.'; text += fraction; break;
    case 5: text += "1234567890123456."; text += fraction; break;  // past 15 digits: fast_float's
    case 6: text += "0.00000000"; text += digits; break;  // long fractions
    default: text += digits; text += '.'; text += fraction; break;
  }
  return text;
}

std::string rows_text(std::mt19937_64& rng, int rows, int channels, const std::string& line_end) {
  std::string text;
  for (int r = 0; r < rows; ++r) {
    if (rng() % 17 == 0) text += line_end;  // a blank line
    if (rng() % 9 == 0) text += " \t";
    for (int c = 0; c < channels; ++c) {
      if (c > 0) text += rng() % 11 == 0 ? "\t " : " ";
      text += number(rng);
    }
    if (rng() % 7 == 0) text += "  ";
    text += line_end;
  }
  return text;
}

}  // namespace

TEST(BvhReaderPaths, CmuClipsReadTheSameOnEveryPath) {
  for (const char* name : {"01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"}) {
    const std::string text = km::testing::file_text(km::testing::cmu_path(name));
    ASSERT_FALSE(text.empty()) << name;
    expect_paths_agree(text, name);
    // The default threshold takes the two-thread path on these (each over a megabyte of rows).
    const km::BvhReadResult reference = kd::read_bvh_byte_by_byte(text, "paths.bvh");
    ASSERT_TRUE(reference.ok()) << name;
    expect_same_reading(kd::read_bvh_with(text, "paths.bvh", {}, kd::RowReading{}), reference, name);
  }
}

TEST(BvhReaderPaths, GeneratedRowsOfEveryFormAndLineEnd) {
  std::mt19937_64 rng(11);
  for (const std::string line_end : {"\n", "\r\n", "\r"}) {
    for (int round = 0; round < 40; ++round) {
      const int joints = 1 + static_cast<int>(rng() % 12);
      const int channels = 6 + 3 * (joints - 1);
      const int rows = 1 + static_cast<int>(rng() % 40);
      std::string text = header(joints, rows) + rows_text(rng, rows, channels, line_end);
      if (round % 3 == 0) text.resize(text.size() - line_end.size());  // no line end after the last row
      expect_paths_agree(text, "round " + std::to_string(round));
    }
  }
}

// Random bytes changed, added, taken out or the text cut anywhere in the rows: whatever the
// byte-by-byte reading says, error or values, the fast paths say too.
TEST(BvhReaderPaths, MutatedRowsGiveTheSameErrorOrValues) {
  std::mt19937_64 rng(23);
  const std::string alphabet = "0123456789-+.eE \t\r\n\x01\x7f/,x";
  for (int round = 0; round < 1500; ++round) {
    const int joints = 1 + static_cast<int>(rng() % 6);
    const int channels = 6 + 3 * (joints - 1);
    const int rows = 2 + static_cast<int>(rng() % 30);
    const std::string head = header(joints, rows);
    std::string text = head + rows_text(rng, rows, channels, round % 4 == 0 ? "\r\n" : "\n");
    const std::size_t motion = head.size();
    for (int m = 0, n = 1 + static_cast<int>(rng() % 3); m < n; ++m) {
      const std::size_t at = motion + rng() % (text.size() - motion);
      const char byte = alphabet[rng() % alphabet.size()];
      switch (rng() % 4) {
        case 0: text[at] = byte; break;
        case 1: text.insert(text.begin() + static_cast<std::ptrdiff_t>(at), byte); break;
        case 2: text.erase(at, 1); break;
        default: text.resize(at); break;
      }
    }
    expect_paths_agree(text, "round " + std::to_string(round));
  }
}

// The two-thread split: an error in the second half, rows past Frames:, too few rows, a CR LF
// where the split falls, a last row without a line end or shorter than the 64-byte masks, and
// the limits: each gives the byte-by-byte reading's message and position.
TEST(BvhReaderPaths, TwoThreadSplitKeepsMessagesAndLimits) {
  std::mt19937_64 rng(5);
  const int channels = 6 + 3 * 3;
  const std::string rows = rows_text(rng, 60, channels, "\n");
  const std::string text = header(4, 60) + rows;
  expect_paths_agree(text, "clean");

  std::string late_error = text;
  late_error.replace(late_error.rfind(' ', late_error.size() - 40), 1, "x");
  expect_paths_agree(late_error, "an error in the last rows");
  EXPECT_FALSE(kd::read_bvh_byte_by_byte(late_error, "paths.bvh").ok());

  expect_paths_agree(header(4, 58) + rows, "rows past Frames:");
  EXPECT_EQ(km::read_bvh(header(4, 58) + rows, "paths.bvh").warnings.size(), 1u);
  expect_paths_agree(header(4, 61) + rows, "a row too few");

  // CR LF everywhere: wherever the middle falls, some split lands between a CR and its LF.
  std::string crlf = header(4, 60);
  for (char c : rows) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  for (std::size_t cut = 0; cut < 40; ++cut) expect_paths_agree(crlf.substr(0, crlf.size() - cut), "CR LF, cut " + std::to_string(cut));

  std::string tail = text;
  while (!tail.empty() && tail.back() == '\n') tail.pop_back();
  expect_paths_agree(tail, "no line end at the end");
  expect_paths_agree(header(1, 2) + "1 2 3 4 5 6\n1 2 3 4 5 6", "rows shorter than the masks");

  km::BvhLimits limits;
  limits.max_motion_values = 60 * channels;
  expect_paths_agree(text + "1 2 3\n", "an extra row at max_motion_values", limits);
  limits.max_motion_values = 59 * channels;
  expect_paths_agree(text, "Frames: over max_motion_values", limits);
}
