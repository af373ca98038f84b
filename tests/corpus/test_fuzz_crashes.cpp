// The extraction fuzzer's seeds and the crashes it found (tests/fuzz/seeds/extract/, crash-*.bin
// minimised as found), replayed under plain ctest and the sanitizer build: each file is decoded
// by the fuzz target's own decoder (tests/fuzz/extract_case.hpp) and must satisfy the target's
// properties (keys sorted, unique and in range, first and last frame, finite output, no NaN in
// the reconstruction).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../fuzz/extract_case.hpp"

namespace {

namespace fs = std::filesystem;

fs::path seed_dir() { return fs::path(KEYSCOPE_SOURCE_DIR) / "tests" / "fuzz" / "seeds" / "extract"; }

std::vector<std::string> seed_names() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(seed_dir()))
    if (entry.path().extension() == ".bin") names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::uint8_t> read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string test_name(const testing::TestParamInfo<std::string>& info) {
  std::string name = fs::path(info.param).stem().string();
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

class FuzzSeed : public testing::TestWithParam<std::string> {};

TEST_P(FuzzSeed, HoldsTheFuzzTargetsProperties) {
  const fs::path path = seed_dir() / GetParam();
  const std::vector<std::uint8_t> bytes = read_bytes(path);
  ASSERT_EQ(bytes.size(), fs::file_size(path)) << "cannot read " << path;
  const keyscope::fuzz::ExtractCase c = keyscope::fuzz::decode_extract_case(bytes.data(), bytes.size());
  const std::vector<std::string> violated = keyscope::fuzz::extract_case_violations(c);
  for (const std::string& what : violated) ADD_FAILURE() << path << ": violated: " << what;
}

INSTANTIATE_TEST_SUITE_P(Extract, FuzzSeed, testing::ValuesIn(seed_names()), test_name);

// The crashes are there (a rename or a lost file would silently drop their regression test), and
// they decode to what they were found with: a registry method on a clip the bytes describe.
TEST(FuzzCrashes, KeptAndDecodedAsFound) {
  const std::vector<std::string> names = seed_names();
  for (const char* crash : {"crash-kmeans-no-columns.bin", "crash-optimal-pruned-path.bin"}) {
    ASSERT_NE(std::find(names.begin(), names.end(), crash), names.end()) << crash;
    const std::vector<std::uint8_t> bytes = read_bytes(seed_dir() / crash);
    const keyscope::fuzz::ExtractCase c = keyscope::fuzz::decode_extract_case(bytes.data(), bytes.size());
    ASSERT_GE(c.method, 0) << crash;
    const std::string method(keyscope::extract::key_methods()[static_cast<std::size_t>(c.method)].name);
    EXPECT_NE(std::string(crash).find(method), std::string::npos) << crash << " decodes to method " << method;
  }
}

}  // namespace
