// `keyscope info`: exit codes, the JSON fields, the error on stderr. Runs the built program.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

struct CommandResult {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

std::string slurp(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
}

CommandResult keyscope(const std::string& arguments) {
  const std::filesystem::path folder = std::filesystem::path(KEYSCOPE_BINARY_DIR) / "test_cmd_info";
  std::filesystem::create_directories(folder);
  // One pair of files per test: ctest runs the tests in parallel.
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const std::string out = (folder / (test + ".stdout")).string();
  const std::string err = (folder / (test + ".stderr")).string();
  const std::string command = std::string(KEYSCOPE_BINARY_DIR) + "/app/keyscope " + arguments + " >" + out + " 2>" + err;
  const int status = std::system(command.c_str());
  CommandResult run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out);
  run.err = slurp(err);
  return run;
}

const std::string kCmu = KEYSCOPE_CMU_DIR;

TEST(CmdInfo, TextOnARealClip) {
  const CommandResult run = keyscope("info " + kCmu + "/01_01.bvh");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("frames:      2752"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("120.00 fps"), std::string::npos);
  EXPECT_NE(run.out.find("LeftForeArm  [3 Zrotation Yrotation Xrotation]  ZYX"), std::string::npos);
  EXPECT_NE(run.out.find("T-pose frame: 0"), std::string::npos);
  EXPECT_TRUE(run.err.empty()) << run.err;
}

TEST(CmdInfo, JsonFields) {
  const CommandResult run = keyscope("info --json " + kCmu + "/Boxing_Toes.bvh");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info["frames"], 3069);
  EXPECT_DOUBLE_EQ(info["frame_time"].get<double>(), 0.01);
  EXPECT_DOUBLE_EQ(info["fps"].get<double>(), 100.0);
  EXPECT_DOUBLE_EQ(info["duration"].get<double>(), 30.69);
  EXPECT_EQ(info["channel_count"], 66);
  EXPECT_EQ(info["joint_count"], 21);
  EXPECT_EQ(info["end_site_count"], 5);
  EXPECT_EQ(info["root_count"], 1);
  EXPECT_EQ(info["units"], "cm");
  EXPECT_NEAR(info["height_m"].get<double>(), 1.73, 0.01);
  EXPECT_TRUE(info["tpose_frame"].is_null());
  ASSERT_EQ(info["warnings"].size(), 1u);  // the file has one row more than "Frames: 3069"
  EXPECT_EQ(info["warnings"][0]["code"], "extra_frames");
  EXPECT_EQ(info["warnings"][0]["line"], 3199);
  ASSERT_EQ(info["joints"].size(), 26u);
  EXPECT_EQ(info["joints"][0]["name"], "Hips");
  EXPECT_EQ(info["joints"][0]["rotation_order"], "ZXY");
  EXPECT_EQ(info["joints"][0]["channels"].size(), 6u);
  EXPECT_EQ(info["joints"][1]["parent"], 0);
}

TEST(CmdInfo, CmuJsonHasTheTPoseAndUnits) {
  const CommandResult run = keyscope("info " + kCmu + "/01_03.bvh --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  EXPECT_EQ(info["frames"], 4511);
  EXPECT_EQ(info["tpose_frame"], 0);
  EXPECT_EQ(info["units"], "cmu");
  EXPECT_TRUE(info["warnings"].empty());
}

TEST(CmdInfo, BadFileIsExit2WithTheLocationOnStderr) {
  const std::filesystem::path folder = std::filesystem::path(KEYSCOPE_BINARY_DIR) / "test_cmd_info";
  std::filesystem::create_directories(folder);
  const std::filesystem::path bad = folder / "bad.bvh";
  std::ofstream(bad) << "HIERARCHY\nROOT r\n{\n  OFFSET 0 0 0\n  CHANNELS 1 Xrotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.1\n0.0-7.5\n";
  const CommandResult run = keyscope("info " + bad.string());
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_NE(run.err.find(bad.string() + ":10:1: error: frame 0, r.Xrotation: expected a number, found \"0.0-7.5\""),
            std::string::npos)
      << run.err;
}

TEST(CmdInfo, MissingFileAndBadOptionsAreExit2) {
  EXPECT_EQ(keyscope("info /nonexistent/clip.bvh").exit_code, 2);
  EXPECT_EQ(keyscope("info").exit_code, 2);
  EXPECT_EQ(keyscope("info --no-such-flag " + kCmu + "/01_01.bvh").exit_code, 2);
  EXPECT_EQ(keyscope("info --help").exit_code, 0);
}

// A CMU clip: only the root has position channels, and its OFFSET is 0, so the readings agree.
TEST(CmdInfo, PositionChannelsOfACmuClipReadTheSameEitherWay) {
  const CommandResult run = keyscope("info --json " + kCmu + "/01_01.bvh");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json info = nlohmann::json::parse(run.out);
  const nlohmann::json& channels = info["position_channels"];
  EXPECT_EQ(channels["reading"], "replace");
  EXPECT_EQ(channels["joints_with_position_channels"], 1);
  EXPECT_EQ(channels["joints_where_readings_differ"], 0);
  EXPECT_EQ(channels["readings_differ"], false);
  EXPECT_EQ(info["frames"], 2752);  // the other fields stay
  const CommandResult text = keyscope("info " + kCmu + "/01_01.bvh");
  EXPECT_NE(text.out.find("  position channels: replace (1 joint with position channels; add and replace give the "
                          "same poses)\n"),
            std::string::npos)
      << text.out;
}

// tests/corpus/valid/position_channel_on_child.bvh: Stretchy has OFFSET 0 1 0 and a Yposition
// channel, so add and replace differ there (the root's channels are on a zero OFFSET).
TEST(CmdInfo, PositionChannelsOnAJointWithAnOffsetOnTheirAxisMakeTheReadingsDiffer) {
  const std::string clip = std::string(KEYSCOPE_SOURCE_DIR) + "/tests/corpus/valid/position_channel_on_child.bvh";
  const CommandResult run = keyscope("info --json " + clip);
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json channels = nlohmann::json::parse(run.out)["position_channels"];
  EXPECT_EQ(channels["reading"], "replace");
  EXPECT_EQ(channels["joints_with_position_channels"], 2);
  EXPECT_EQ(channels["joints_where_readings_differ"], 1);
  EXPECT_EQ(channels["readings_differ"], true);
  const CommandResult add = keyscope("info --json --position-channels add " + clip);
  ASSERT_EQ(add.exit_code, 0) << add.err;
  EXPECT_EQ(nlohmann::json::parse(add.out)["position_channels"]["reading"], "add");
  const CommandResult text = keyscope("info --position-channels add " + clip);
  EXPECT_NE(text.out.find("  position channels: add (2 joints with position channels; add and replace differ on 1 of "
                          "them, whose OFFSET is not 0 on a channel's axis)\n"),
            std::string::npos)
      << text.out;
}

TEST(CmdInfo, BadPositionChannelsWordIsExit2NamingTheOptionAndTheWords) {
  const CommandResult run = keyscope("info --position-channels sideways " + kCmu + "/01_01.bvh");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--position-channels"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("sideways"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("replace"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("add"), std::string::npos) << run.err;
}

// One shared option (cli_common.hpp's MotionOptions) on every command that reads a clip's motion,
// and on the root for the bare `keyscope FILE`.
TEST(CmdMotionOptions, EveryCommandThatReadsMotionTakesPositionChannels) {
  for (const std::string command : {"info", "extract", "compare", "table", "batch", "reduce", "render", "view", ""}) {
    const CommandResult run = keyscope(command + " --help");
    EXPECT_EQ(run.exit_code, 0) << command;
    EXPECT_NE(run.out.find("--position-channels"), std::string::npos) << "keyscope " << command << " --help";
  }
}

// The extraction commands measure under the asked reading and say which in their JSON; on a CMU
// clip the two readings give the same keys and errors.
TEST(CmdMotionOptions, ExtractJsonSaysTheReadingAndCmuIsTheSameUnderBoth) {
  const CommandResult replace = keyscope("extract --json - " + kCmu + "/01_01.bvh");
  const CommandResult add = keyscope("extract --json - --position-channels add " + kCmu + "/01_01.bvh");
  ASSERT_EQ(replace.exit_code, 0) << replace.err;
  ASSERT_EQ(add.exit_code, 0) << add.err;
  nlohmann::json a = nlohmann::json::parse(replace.out), b = nlohmann::json::parse(add.out);
  EXPECT_EQ(a["position_channels"], "replace");
  EXPECT_EQ(b["position_channels"], "add");
  EXPECT_EQ(a["keys"], b["keys"]);
  EXPECT_EQ(a["error"]["position_mean"], b["error"]["position_mean"]);
  EXPECT_EQ(a["error"]["position_max"], b["error"]["position_max"]);
}

}  // namespace
