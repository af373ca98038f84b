// The CLI on the corpus: `keyscope extract` exits 2 on every invalid file with the reader's error
// on stderr naming the file and line ("error: <file>:<line>:<col>: ..."), exits 0 on the valid
// files, and exits 2 on a missing file or a bad option. Runs the real executable.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "corpus.hpp"
#include "keyscope/motion/bvh_reader.hpp"

namespace keyscope::corpus {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string quoted(const fs::path& path) {
  std::string text(1, '\'');
  text.append(path.string()).append(1, '\'');
  return text;
}

// Runs `keyscope <arguments>` (arguments already shell-quoted) and collects exit code and output.
CliRun keyscope(const std::string& arguments, const std::string& tag) {
  const fs::path binary = fs::path(KEYSCOPE_BINARY_DIR) / "app" / "keyscope";
  const fs::path folder = fs::path(KEYSCOPE_BINARY_DIR) / "cli_bad_input";
  fs::create_directories(folder);
  const fs::path out = folder / (tag + ".out");
  const fs::path err = folder / (tag + ".err");
  std::string command = quoted(binary);
  command.append(" ").append(arguments).append(" >").append(quoted(out));
  command.append(" 2>").append(quoted(err)).append(" </dev/null");
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.out = read_bytes(out);
  run.err = read_bytes(err);
  return run;
}

std::string tag_of(const std::string& name) { return name.substr(0, name.rfind('.')); }

std::string param_name(const testing::TestParamInfo<std::string>& info) {
  std::string name = tag_of(info.param);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class ExtractOnInvalid : public testing::TestWithParam<std::string> {};

TEST_P(ExtractOnInvalid, ExitsTwoNamingFileAndLine) {
  const auto& entry = manifest()["invalid"][GetParam()];
  const fs::path path = corpus_dir() / "invalid" / GetParam();
  const CliRun run = keyscope("extract " + quoted(path), "invalid_" + tag_of(GetParam()));
  if (entry.contains("limits")) {
    // Invalid only under a lowered reader limit; the CLI reads with the defaults.
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return;
  }
  EXPECT_EQ(run.exit_code, 2) << run.err;
  const int line = entry["line"].get<int>();
  const std::string where = path.string() + ":" + std::to_string(line) + ":";
  EXPECT_NE(run.err.find(where), std::string::npos) << "stderr: " << run.err;
  EXPECT_NE(run.err.find("error"), std::string::npos) << run.err;
}

INSTANTIATE_TEST_SUITE_P(Corpus, ExtractOnInvalid, testing::ValuesIn(manifest_names("invalid")),
                         param_name);

class ExtractOnValid : public testing::TestWithParam<std::string> {};

TEST_P(ExtractOnValid, ExitsZero) {
  const fs::path path = corpus_dir() / "valid" / GetParam();
  const CliRun run = keyscope("extract " + quoted(path), "valid_" + tag_of(GetParam()));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_FALSE(run.out.empty());
  const auto& entry = manifest()["valid"][GetParam()];
  // A warning of the reader reaches the user on stderr.
  if (!entry["warnings"].empty()) {
    EXPECT_NE(run.err.find("warning"), std::string::npos) << run.err;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, ExtractOnValid, testing::ValuesIn(manifest_names("valid")), param_name);

TEST(Cli, MissingFileAndFolderExitTwo) {
  const fs::path missing = corpus_dir() / "no-such-file.bvh";
  const CliRun run = keyscope("extract " + quoted(missing), "missing");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find(missing.string()), std::string::npos) << run.err;
  EXPECT_EQ(keyscope("extract " + quoted(corpus_dir()), "folder").exit_code, 2);
}

TEST(Cli, BadOptionExitsTwoNamingIt) {
  const fs::path valid = corpus_dir() / "valid" / "cmu_style_zyx.bvh";
  const CliRun bad = keyscope("extract --no-such-option " + quoted(valid), "bad_option");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE((bad.err + bad.out).find("no-such-option"), std::string::npos) << bad.err;
  EXPECT_EQ(keyscope("no-such-command", "bad_command").exit_code, 2);
  EXPECT_EQ(keyscope("extract", "no_file").exit_code, 2);
}

}  // namespace
}  // namespace keyscope::corpus
