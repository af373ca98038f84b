// The malformed-input corpus (tests/corpus/, written by make_corpus.py): every valid file reads
// as its manifest entry says, every invalid file gives its error code at its line, every error
// code of the reader is reached, no prefix of a valid file crashes, and line endings and tabs
// do not change what a file reads as.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "../motion/bvh_test_util.hpp"
#include "corpus.hpp"
#include "keyscope/motion/bvh_reader.hpp"

namespace keyscope::corpus {
namespace {

using motion::BvhErrorCode;
using motion::BvhReadResult;
using motion::Clip;
using motion::testing::expect_same_clip;

std::string describe(const BvhReadResult& result) {
  if (result.error) return result.error->to_string();
  return "read fine";
}

// CRLF and lone CR turned into LF (the line count stays: each is one line end).
std::string to_lf(const std::string& bytes) {
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (bytes[i] == '\r') {
      out += '\n';
      if (i + 1 < bytes.size() && bytes[i + 1] == '\n') ++i;
    } else {
      out += bytes[i];
    }
  }
  return out;
}

std::string replace_all(const std::string& text, std::string_view from, std::string_view to) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text.compare(i, from.size(), from) == 0) {
      out += to;
      i += from.size();
    } else {
      out += text[i++];
    }
  }
  return out;
}

std::vector<std::string> warning_names(const BvhReadResult& result) {
  std::vector<std::string> names;
  for (const auto& warning : result.warnings) {
    names.emplace_back(motion::warning_code_name(warning.code));
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string param_name(const testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(0, info.param.rfind('.'));
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

// --- valid/ -----------------------------------------------------------------------------------

class ValidFile : public testing::TestWithParam<std::string> {};

TEST_P(ValidFile, ReadsAsTheManifestSays) {
  const auto& entry = manifest()["valid"][GetParam()];
  const auto path = corpus_dir() / "valid" / GetParam();
  const BvhReadResult result = motion::read_bvh(read_bytes(path), path.string());
  ASSERT_TRUE(result.ok()) << describe(result);
  EXPECT_FALSE(result.error.has_value());
  const Clip& clip = *result.clip;
  EXPECT_EQ(clip.joint_count(), entry["joints"].get<int>());
  EXPECT_EQ(clip.end_site_count(), entry["end_sites"].get<int>());
  EXPECT_EQ(clip.channel_count, entry["channels"].get<int>());
  EXPECT_EQ(clip.frame_count, entry["frames"].get<int>());
  EXPECT_DOUBLE_EQ(clip.frame_time, entry["frame_time"].get<double>());
  ASSERT_EQ(clip.values.size(), static_cast<std::size_t>(clip.frame_count) * clip.channel_count);
  if (entry.contains("value")) {
    const auto& value = entry["value"];
    const int frame = value["frame"].get<int>();
    const int channel = value["channel"].get<int>();
    ASSERT_LT(frame, clip.frame_count);
    ASSERT_LT(channel, clip.channel_count);
    // Exact: the manifest holds the double nearest the file's text, as the reader must.
    EXPECT_EQ(clip.value(frame, channel), value["is"].get<double>())
        << "frame " << frame << ", " << clip.column_label(channel);
  }
  std::vector<std::string> expected_warnings = entry["warnings"].get<std::vector<std::string>>();
  std::sort(expected_warnings.begin(), expected_warnings.end());
  EXPECT_EQ(warning_names(result), expected_warnings);
  for (const auto& warning : result.warnings) {
    EXPECT_EQ(warning.file, path.string());
    EXPECT_GT(warning.line, 0) << warning.to_string();
    EXPECT_FALSE(warning.message.empty());
  }
}

TEST_P(ValidFile, FileAndMemoryReadersAgree) {
  const auto path = corpus_dir() / "valid" / GetParam();
  const BvhReadResult from_file = motion::read_bvh_file(path);
  const BvhReadResult from_memory = motion::read_bvh(read_bytes(path), path.string());
  ASSERT_TRUE(from_file.ok()) << describe(from_file);
  ASSERT_TRUE(from_memory.ok());
  expect_same_clip(*from_file.clip, *from_memory.clip);
}

// Every prefix is a clip or an error with a line inside the prefix; never a crash (the
// sanitizer build runs this too). A prefix that reads can hold no more frames than the file.
TEST_P(ValidFile, EveryPrefixReadsOrFailsCleanly) {
  const std::string bytes = read_bytes(corpus_dir() / "valid" / GetParam());
  const BvhReadResult whole = motion::read_bvh(bytes, "whole");
  ASSERT_TRUE(whole.ok());
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    const std::string_view prefix(bytes.data(), length);
    const BvhReadResult result = motion::read_bvh(prefix, "prefix");
    ASSERT_NE(result.clip.has_value(), result.error.has_value()) << "length " << length;
    if (result.error) {
      const int lines = 1 + static_cast<int>(std::count(prefix.begin(), prefix.end(), '\n') +
                                             std::count(prefix.begin(), prefix.end(), '\r'));
      EXPECT_GE(result.error->line, 1) << "length " << length << ": " << describe(result);
      EXPECT_LE(result.error->line, lines + 1) << "length " << length << ": " << describe(result);
      EXPECT_FALSE(result.error->message.empty());
    } else {
      EXPECT_LE(result.clip->frame_count, whole.clip->frame_count) << "length " << length;
    }
  }
}

// The file as it is, with LF, CRLF and CR-only line ends, and with tabs for the spaces between
// words, reads the same. (Files whose names hold spaces keep them: a tab would change the name.)
TEST_P(ValidFile, LineEndingsAndTabsDoNotMatter) {
  const std::string original = read_bytes(corpus_dir() / "valid" / GetParam());
  const std::string bytes = to_lf(original);
  const BvhReadResult lf = motion::read_bvh(bytes, "lf");
  ASSERT_TRUE(lf.ok()) << describe(lf);

  std::vector<std::pair<std::string, std::string>> variants = {
      {"as is", original},
      {"crlf", replace_all(bytes, "\n", "\r\n")},
      {"cr", replace_all(bytes, "\n", "\r")},
  };
  bool names_have_spaces = false;
  for (const auto& joint : lf.clip->joints) {
    names_have_spaces |= joint.name.find(' ') != std::string::npos;
  }
  if (!names_have_spaces) variants.emplace_back("tabs", replace_all(bytes, " ", "\t"));
  for (const auto& [label, text] : variants) {
    SCOPED_TRACE(label);
    const BvhReadResult other = motion::read_bvh(text, label);
    ASSERT_TRUE(other.ok()) << describe(other);
    expect_same_clip(*lf.clip, *other.clip);
    EXPECT_EQ(warning_names(other), warning_names(lf));
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, ValidFile, testing::ValuesIn(manifest_names("valid")), param_name);

// --- invalid/ ---------------------------------------------------------------------------------

class InvalidFile : public testing::TestWithParam<std::string> {};

TEST_P(InvalidFile, GivesItsErrorAtItsLine) {
  const auto& entry = manifest()["invalid"][GetParam()];
  const auto path = corpus_dir() / "invalid" / GetParam();
  const BvhReadResult result =
      motion::read_bvh(read_bytes(path), path.string(), limits_for(entry));
  ASSERT_FALSE(result.ok()) << "read as a clip of " << result.clip->frame_count << " frames";
  ASSERT_TRUE(result.error.has_value());
  const auto& error = *result.error;
  EXPECT_EQ(motion::error_code_name(error.code), entry["code"].get<std::string>())
      << error.to_string();
  EXPECT_EQ(error.line, entry["line"].get<int>()) << error.to_string();
  EXPECT_EQ(error.file, path.string());
  EXPECT_FALSE(error.message.empty());
  // Line 0 only for what has no place in the text (a limit on the whole input).
  if (error.line > 0) {
    EXPECT_GE(error.column, 1) << error.to_string();
    // The one-line form names file, line and column, as the CLI prints it.
    EXPECT_NE(error.to_string().find(path.string() + ":" + std::to_string(error.line) + ":" +
                                     std::to_string(error.column) + ": "),
              std::string::npos)
        << error.to_string();
  }
}

// The same error at the same line whatever the line endings (LF, CRLF, CR).
TEST_P(InvalidFile, SameErrorWithCrlfAndCr) {
  const auto& entry = manifest()["invalid"][GetParam()];
  const std::string bytes = to_lf(read_bytes(corpus_dir() / "invalid" / GetParam()));
  const auto limits = limits_for(entry);
  const BvhReadResult lf = motion::read_bvh(bytes, "lf", limits);
  ASSERT_TRUE(lf.error.has_value());
  EXPECT_EQ(motion::error_code_name(lf.error->code), entry["code"].get<std::string>());
  for (const std::string ending : {"\r\n", "\r"}) {
    const BvhReadResult other = motion::read_bvh(replace_all(bytes, "\n", ending), "other", limits);
    ASSERT_TRUE(other.error.has_value()) << (ending == "\r" ? "CR" : "CRLF");
    EXPECT_EQ(other.error->code, lf.error->code) << other.error->to_string();
    EXPECT_EQ(other.error->line, lf.error->line) << other.error->to_string();
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, InvalidFile, testing::ValuesIn(manifest_names("invalid")),
                         param_name);

// --- the corpus as a whole --------------------------------------------------------------------

// Every file on disk is in the manifest and every entry has its file: nothing goes untested.
TEST(Corpus, ManifestAndFoldersMatch) {
  for (const char* folder : {"valid", "invalid"}) {
    std::set<std::string> on_disk;
    for (const auto& item : std::filesystem::directory_iterator(corpus_dir() / folder)) {
      on_disk.insert(item.path().filename().string());
    }
    const auto listed = manifest_names(folder);
    EXPECT_EQ(on_disk, std::set<std::string>(listed.begin(), listed.end())) << folder;
  }
  EXPECT_GE(manifest_names("valid").size(), 40u);
  EXPECT_GE(manifest_names("invalid").size(), 60u);
}

// Every code of BvhErrorCode is given by at least one invalid file (FileUnreadable by a path
// that does not exist). Walks the enum until error_code_name says "unknown", so a code added
// later without a corpus file fails here.
TEST(Corpus, EveryErrorCodeIsReached) {
  std::set<std::string> reached;
  for (const auto& [name, entry] : manifest()["invalid"].items()) {
    reached.insert(entry["code"].get<std::string>());
  }
  const BvhReadResult missing = motion::read_bvh_file(corpus_dir() / "no-such-file.bvh");
  ASSERT_TRUE(missing.error.has_value());
  EXPECT_EQ(missing.error->code, BvhErrorCode::FileUnreadable);
  EXPECT_NE(missing.error->message, "");
  reached.insert(std::string(motion::error_code_name(missing.error->code)));

  int codes = 0;
  for (int value = 0;; ++value) {
    const std::string_view name = motion::error_code_name(static_cast<BvhErrorCode>(value));
    if (name == "unknown") break;
    ++codes;
    EXPECT_TRUE(reached.count(std::string(name))) << "no corpus file gives " << name;
  }
  EXPECT_GE(codes, 30);
  // And no manifest entry names a code the reader does not have.
  std::set<std::string> known;
  for (int value = 0; value < codes; ++value) {
    known.insert(std::string(motion::error_code_name(static_cast<BvhErrorCode>(value))));
  }
  for (const auto& code : reached) EXPECT_TRUE(known.count(code)) << code;
}

// A folder is not a file: FileUnreadable, not a crash or an empty clip.
TEST(Corpus, DirectoryIsUnreadable) {
  const BvhReadResult result = motion::read_bvh_file(corpus_dir());
  ASSERT_TRUE(result.error.has_value());
  EXPECT_EQ(result.error->code, BvhErrorCode::FileUnreadable);
}

}  // namespace
}  // namespace keyscope::corpus
