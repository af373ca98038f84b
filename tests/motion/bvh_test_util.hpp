#pragma once
// Small helpers for the motion tests: read inline BVH text or a CMU clip, replace line endings.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "keyscope/motion/bvh_reader.hpp"

namespace keyscope::motion::testing {

// A clip of Debian's assimp-testmodels (KEYSCOPE_CMU_DIR), its path, its bytes, read (a clip
// that does not read fails the test and gives an empty clip).
inline std::string cmu_path(const std::string& name) { return std::string(KEYSCOPE_CMU_DIR) + "/" + name; }

inline std::string file_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

inline Clip read_cmu(const std::string& name) {
  BvhReadResult result = read_bvh_file(cmu_path(name));
  EXPECT_TRUE(result.ok()) << (result.error ? result.error->to_string() : "");
  return result.ok() ? std::move(*result.clip) : Clip{};
}

// Reads `text`; fails the test (with the diagnostic) when it does not read.
inline Clip read_ok(std::string_view text, std::size_t expected_warnings = 0) {
  BvhReadResult result = read_bvh(text, "test.bvh");
  if (!result.ok()) {
    ADD_FAILURE() << result.error->to_string("error");
    return {};
  }
  EXPECT_EQ(result.warnings.size(), expected_warnings);
  for (const BvhWarning& warning : result.warnings) ::testing::Test::RecordProperty("warning", warning.to_string());
  return std::move(*result.clip);
}

// Reads `text`, which must fail; returns the error.
inline BvhError read_error(std::string_view text, const BvhLimits& limits = {}) {
  BvhReadResult result = read_bvh(text, "bad.bvh", limits);
  if (result.ok()) {
    ADD_FAILURE() << "read without error:\n" << text;
    return {};
  }
  EXPECT_FALSE(result.clip.has_value());
  return *result.error;
}

// The same skeleton: every joint's name, parent, end-site flag, offset, channels and first column,
// the channel count and the frame time (bit for bit: the same text must give the same doubles).
inline void expect_same_skeleton(const Clip& a, const Clip& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    SCOPED_TRACE("joint " + std::to_string(j));
    EXPECT_EQ(a.joints[j].name, b.joints[j].name);
    EXPECT_EQ(a.joints[j].parent, b.joints[j].parent);
    EXPECT_EQ(a.joints[j].is_end_site, b.joints[j].is_end_site);
    EXPECT_EQ(a.joints[j].offset, b.joints[j].offset);
    EXPECT_EQ(a.joints[j].channels, b.joints[j].channels);
    EXPECT_EQ(a.joints[j].first_column, b.joints[j].first_column);
  }
  EXPECT_EQ(a.channel_count, b.channel_count);
  EXPECT_EQ(a.frame_time, b.frame_time);
}

// Every field of the two clips: the skeleton and the motion values, bit for bit.
inline void expect_same_clip(const Clip& a, const Clip& b) {
  expect_same_skeleton(a, b);
  EXPECT_EQ(a.frame_count, b.frame_count);
  EXPECT_EQ(a.values, b.values);
}

// "Clip01_01", "Clip01_03", "BoxingToes": test names for the real clips' parameterised tests.
inline std::string real_clip_test_name(const ::testing::TestParamInfo<const char*>& clip) {
  std::string name;
  for (const char* c = clip.param; *c != '\0' && *c != '.'; ++c)
    if (std::isalnum(static_cast<unsigned char>(*c)) || *c == '_') name += *c;
  return std::isdigit(static_cast<unsigned char>(name[0])) ? "Clip" + name : name;
}

inline std::string replace_all(std::string text, std::string_view from, std::string_view to) {
  std::size_t at = 0;
  while ((at = text.find(from, at)) != std::string::npos) {
    text.replace(at, from.size(), to);
    at += to.size();
  }
  return text;
}

// A root with 6 channels, one child with 3, an end site; two frames. Line numbers matter to the
// error tests: MOTION is line 16, the rows are lines 19 and 20.
inline constexpr std::string_view kSmallClip =
    "HIERARCHY\n"                                                                  // 1
    "ROOT Hips\n"                                                                  // 2
    "{\n"                                                                          // 3
    "\tOFFSET 0 0 0\n"                                                             // 4
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"   // 5
    "\tJOINT Chest\n"                                                              // 6
    "\t{\n"                                                                        // 7
    "\t\tOFFSET 0 10 0\n"                                                          // 8
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"                               // 9
    "\t\tEnd Site\n"                                                               // 10
    "\t\t{\n"                                                                      // 11
    "\t\t\tOFFSET 0 5 0\n"                                                         // 12
    "\t\t}\n"                                                                      // 13
    "\t}\n"                                                                        // 14
    "}\n"                                                                          // 15
    "MOTION\n"                                                                     // 16
    "Frames: 2\n"                                                                  // 17
    "Frame Time: 0.04\n"                                                           // 18
    "1 2 3 10 20 30 40 50 60\n"                                                    // 19
    "4 5 6 0 0 0 0 0 0\n";                                                         // 20

}  // namespace keyscope::motion::testing
