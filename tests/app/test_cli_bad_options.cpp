// Bad invocations of every command as a new user types them: wrong words, negative, zero, huge
// and fractional numbers, missing values and files, a folder for a file, an option twice, options
// that do not go together. Each must print one line on stderr, naming what was wrong, and
// nothing on stdout, then exit 2. Runs the built executable.
#include <gtest/gtest.h>

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace {

using keyscope::test::cmu;

struct BadInvocation {
  const char* name;      // the test's name
  std::string args;      // after `keyscope`
  std::string expected;  // the line contains this
  // The parser refused it, so the line names the command's --help; false for what the command
  // finds out after parsing (a file that does not read, a frame past the clip's end).
  bool parse_error = true;
};

const std::string kClip = cmu("01_01.bvh");
const std::string kFolder = KEYSCOPE_BINARY_DIR;
const std::string kMissing = "/nonexistent/clip.bvh";
// Where a batch would write, should one ever get past its options.
const std::string kBatchOut = " --out " + kFolder + "/test_cli_bad_options_batch";

std::vector<BadInvocation> bad_invocations() {
  std::vector<BadInvocation> table = {
      {"ExtractKeysZero", "extract " + kClip + " --keys 0",
       "keyscope extract: --keys: expected a whole number 1 or more, found \"0\""},
      {"ExtractKeysNegative", "extract " + kClip + " --keys -3", "--keys: expected a whole number 1 or more, found \"-3\""},
      {"ExtractKeysFraction", "extract " + kClip + " --keys 1.5", "--keys: expected a whole number 1 or more, found \"1.5\""},
      {"ExtractKeysWord", "extract " + kClip + " --keys ten", "--keys: expected a whole number 1 or more, found \"ten\""},
      {"ExtractKeysHuge", "extract " + kClip + " --keys 99999999999", "--keys: expected a whole number 1 or more (at most 2147483647)"},
      {"ExtractKeysWithoutValue", "extract " + kClip + " --keys", "--keys: the value is missing"},
      {"ExtractKeysTwice", "extract " + kClip + " --keys 3 --keys 4", "--keys: given 2 times, expected once"},
      {"ExtractUnknownMethod", "extract " + kClip + " --method nope",
       "--method: expected one of isodata, uniform, saliency, optimal, minimax, simplify, kmeans, found \"nope\""},
      {"ExtractBudgetAndCount", "extract " + kClip + " --max-error 1cm --keys 3", "--keys and --max-error do not go together"},
      {"ExtractBudgetUnit", "extract " + kClip + " --max-error 1parsec",
       "--max-error: expected a positive number and cm, mm, m or deg, found \"1parsec\""},
      {"ExtractBudgetZero", "extract " + kClip + " --max-error 0cm", "found \"0cm\""},
      {"ExtractUnknownOption", "extract " + kClip + " --no-such-flag", "unknown option or extra argument: --no-such-flag"},
      {"ExtractTwoFiles", "extract " + kClip + " " + kClip, "unknown option or extra argument: " + kClip},
      {"ExtractNoFile", "extract", "keyscope extract: FILE is required"},
      {"ExtractWordWithoutValue", "extract " + kClip + " --interp", "--interp: the value is missing"},
      {"ExtractUnknownWord", "extract " + kClip + " --interp bezier", "--interp: expected one of linear, slerp, cubic, found \"bezier\""},
      {"ExtractIterationsNegative", "extract " + kClip + " --iterations -1", "--iterations: expected a whole number 0 or more"},
      {"ExtractMergesWord", "extract " + kClip + " --max-merges many", "--max-merges: expected a whole number 0 or more"},
      {"ExtractPoseWindowZero", "extract " + kClip + " --clusters pose --pose-window 0",
       "--pose-window: expected a number of seconds greater than 0, or inf, found \"0\""},
      {"ExtractPoseWindowNan", "extract " + kClip + " --pose-window nan", "--pose-window: expected a number of seconds"},
      {"ExtractPoseWindowWord", "extract " + kClip + " --pose-window wide", "--pose-window: expected a number of seconds"},
      {"ExtractWeightsMissingFile", "extract " + kClip + " --weights " + kMissing,
       "--weights: expected hierarchy, equal or a weights file, found \"" + kMissing + "\" (no such file)"},
      {"ExtractWeightsFolder", "extract " + kClip + " --weights " + kFolder, "(not a file)"},
      {"ExtractEulerFilterWord", "extract " + kClip + " --euler-filter maybe", "--euler-filter: expected one of on, off"},
      {"ExtractPinWord", "extract " + kClip + " --pin first",
       "keyscope extract: --pin: expected frame numbers 0 or more separated by commas (0,120,350), found \"first\""},
      {"ExtractPinNegative", "extract " + kClip + " --pin 4,-3", "--pin: expected frame numbers 0 or more separated by commas"},
      {"ExtractPinEmptyItem", "extract " + kClip + " --pin 4,,9", "found \"4,,9\""},
      {"ExtractPinFraction", "extract " + kClip + " --pin 2.5", "found \"2.5\""},
      {"ExtractPinPastTheEnd", "extract " + kClip + " --method optimal --pin 10,2752", "--pin 2752: the clip has frames 0 to 2751", false},
      {"ComparePinPastTheEnd", "compare " + kClip + " --pin 9999", "--pin 9999: the clip has frames 0 to 2751", false},
      {"ExtractMissingFile", "extract " + kMissing, kMissing + ": cannot read the file: no such file", false},
      {"ExtractFolder", "extract " + kFolder, kFolder + ": cannot read the file: not a regular file", false},
      {"InfoNoFile", "info", "keyscope info: FILE is required"},
      {"InfoPositionChannelsWord", "info " + kClip + " --position-channels sideways",
       "keyscope info: --position-channels: expected one of replace, add, found \"sideways\""},
      {"InfoFolder", "info " + kFolder, "cannot read the file: not a regular file", false},
      {"CompareKeysZero", "compare " + kClip + " --keys 0", "keyscope compare: --keys: expected a whole number 1 or more"},
      {"CompareDispersionWord", "compare " + kClip + " --dispersion nope", "--dispersion: expected one of within, variance, printed"},
      {"TableNoFile", "table", "keyscope table: FILES is required"},
      {"TableKeysZero", "table " + kClip + " --keys 0", "keyscope table: --keys: expected a whole number 1 or more"},
      {"TableMissingFile", "table " + kMissing, "cannot read the file: no such file", false},
      {"BatchNoInput", "batch", "keyscope batch: INPUTS is required"},
      {"BatchJobsZero", "batch " + kClip + " --jobs 0" + kBatchOut, "keyscope batch: --jobs: expected a whole number 1 or more"},
      {"BatchProgressWord", "batch " + kClip + " --progress sometimes" + kBatchOut,
       "--progress: expected one of auto, always, never, found \"sometimes\""},
      {"BatchBudgetAndMethod", "batch " + kClip + " --max-error 1cm --method uniform" + kBatchOut,
       "keyscope batch: --method and --max-error do not go together"},
      {"BatchMissingInput", "batch " + kMissing + kBatchOut, kMissing + ": no such file or folder", false},
      {"ReduceNoOut", "reduce " + kClip, "keyscope reduce: --out is required"},
      {"ReduceOutWithoutValue", "reduce " + kClip + " --out", "--out: the value is missing"},
      {"ReduceKeysZero", "reduce " + kClip + " --out " + kFolder + "/never.bvh --keys 0", "--keys: expected a whole number 1 or more"},
      {"ReduceBudgetAndCount", "reduce " + kClip + " --out " + kFolder + "/never.bvh --keys 5 --max-error 2cm",
       "--keys and --max-error do not go together"},
      {"ExportNoOut", "export " + kClip, "keyscope export: --out is required"},
      {"ExportScaleZero", "export " + kClip + " --out " + kFolder + "/never.glb --scale 0", "keyscope export: --scale: expected a number greater than 0, found \"0\""},
      {"ExportLinear", "export " + kClip + " --out " + kFolder + "/never.glb --interp linear",
       "--interp linear (Euler angles interpolated one by one) has no glTF sampler; export with --interp slerp", false},
      {"RootUnknownOption", "--no-such-option", "keyscope: unknown option or extra argument: --no-such-option"},
  };
#ifdef KEYSCOPE_HAS_VIEWER
  const std::vector<BadInvocation> viewer = {
      {"ComparePlotSize", "compare " + kClip + " --plot " + kFolder + "/never.png --plot-size 10x10",
       "keyscope compare: --plot-size: expected WIDTHxHEIGHT with each in 200..8192, found \"10x10\""},
      {"RenderNoFile", "render", "keyscope render: file is required"},
      {"RenderSize", "render " + kClip + " --size 10x10", "keyscope render: --size: expected WIDTHxHEIGHT (16..8192 each), found \"10x10\""},
      {"RenderViewWord", "render " + kClip + " --view side", "--view: expected one of viewport, full, found \"side\""},
      {"RenderFrameWord", "render " + kClip + " --frame last", "--frame: expected a whole number, found \"last\""},
      {"RenderFramePastTheEnd", "render " + kClip + " --frame 2752", "--frame 2752: the clip has frames 0 to 2751", false},
      {"ViewFramesZero", "view " + kClip + " --frames 0", "keyscope view: --frames: expected a whole number 1 or more, found \"0\""},
      {"ViewWidthTooSmall", "view " + kClip + " --width 10", "--width: expected a whole number from 320 to 8192, found \"10\""},
      {"ViewPresentWord", "view " + kClip + " --present never", "--present: expected one of auto, swap, regions"},
      {"ViewWeightChangesNegative", "view " + kClip + " --bench-weight-changes -1",
       "--bench-weight-changes: expected a whole number 0 or more"},
  };
  table.insert(table.end(), viewer.begin(), viewer.end());
#endif
  return table;
}

// What the test's name shows ctest and a failure: the command line.
void PrintTo(const BadInvocation& bad, std::ostream* out) { *out << "keyscope " << bad.args; }

class CliBadOptions : public testing::TestWithParam<BadInvocation> {};

TEST_P(CliBadOptions, OneLineOnStderrThenExitTwo) {
  const BadInvocation& bad = GetParam();
  const keyscope::test::CliRunApart run = keyscope::test::run_keyscope_apart(bad.args);
  EXPECT_EQ(run.code, 2) << "keyscope " << bad.args << "\n" << run.err;
  EXPECT_TRUE(run.out.empty()) << "keyscope " << bad.args << " printed on stdout:\n" << run.out;
  ASSERT_FALSE(run.err.empty()) << "keyscope " << bad.args;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "keyscope " << bad.args << ":\n" << run.err;
  EXPECT_EQ(run.err.back(), '\n') << run.err;
  EXPECT_NE(run.err.find(bad.expected), std::string::npos) << "keyscope " << bad.args << ":\n" << run.err;
  if (bad.parse_error) {
    // The way on: the failing command's own --help.
    std::string command = "keyscope";
    if (bad.args[0] != '-') command.append(" ").append(bad.args, 0, bad.args.find(' '));
    EXPECT_NE(run.err.find("(" + command + " --help lists the options)"), std::string::npos) << run.err;
  }
}

std::string invocation_name(const testing::TestParamInfo<BadInvocation>& param) { return param.param.name; }

INSTANTIATE_TEST_SUITE_P(EveryCommand, CliBadOptions, testing::ValuesIn(bad_invocations()), invocation_name);

// --help still prints the whole usage, on stdout, and exits 0.
TEST(CliHelp, HelpIsTheUsageAndExitsZero) {
  const keyscope::test::CliRunApart run = keyscope::test::run_keyscope_apart("extract --help");
  EXPECT_EQ(run.code, 0);
  EXPECT_NE(run.out.find("Usage:"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("--keys"), std::string::npos) << run.out;
  EXPECT_TRUE(run.err.empty()) << run.err;
}

}  // namespace
