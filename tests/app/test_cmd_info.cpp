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

}  // namespace
