// Real motion capture from anywhere: the same motion written another way gives the same
// answer, glitches and fast motion do not fool Eq. 2 or the T-pose rule, and the second studio's
// clips (../shared/corpus/bandai-namco, when present) extract without Eq. 2 collapsing. Built at
// test time from the Debian CMU clips; runs the built keyscope end to end.
#include <gtest/gtest.h>

#include "../bandai_namco.hpp"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "keyscope/extract/rotation.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/bvh_writer.hpp"
#include "keyscope/motion/clip_analysis.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace fs = std::filesystem;
namespace km = keyscope::motion;
namespace ke = keyscope::extract;

namespace {

using keyscope::test::cmu;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "keyscope_real_data";
  fs::create_directories(dir);
  return dir / name;
}

km::Clip read_clip(const fs::path& path) {
  km::BvhReadResult read = km::read_bvh_file(path);
  if (!read.ok()) {
    ADD_FAILURE() << path << ": " << read.error->to_string();
    return {};
  }
  return std::move(*read.clip);
}

nlohmann::json extract_json(const fs::path& path, const std::string& options = "") {
  const keyscope::test::CliRun run = keyscope::test::run_keyscope("extract " + path.string() + " --json - " + options, false);
  EXPECT_EQ(run.code, 0) << path;
  return run.code == 0 ? nlohmann::json::parse(run.out) : nlohmann::json::object();
}

nlohmann::json info_json(const fs::path& path) {
  const keyscope::test::CliRun run = keyscope::test::run_keyscope("info " + path.string() + " --json", false);
  EXPECT_EQ(run.code, 0) << path;
  return run.code == 0 ? nlohmann::json::parse(run.out) : nlohmann::json::object();
}

double wrap180(double degrees) {
  double w = std::fmod(degrees, 360.0);
  if (w > 180.0) w -= 360.0;
  if (w <= -180.0) w += 360.0;
  return w;
}

// The largest extent of the clip's world positions over every frame: the scale of "1e-9 of it".
double extent(const km::Clip& clip) {
  const km::PositionMatrix p = km::world_positions_all_frames(clip);
  double low = 1e300, high = -1e300;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    low = std::min(low, p.data()[i]);
    high = std::max(high, p.data()[i]);
  }
  return high - low;
}

// The columns of a joint's rotation channels in CHANNELS order.
std::vector<int> rotation_columns(const km::Joint& joint) {
  std::vector<int> columns;
  for (std::size_t c = 0; c < joint.channels.size(); ++c)
    if (km::is_rotation(joint.channels[c])) columns.push_back(joint.first_column + static_cast<int>(c));
  return columns;
}

// Every odd frame's triples (joints with three rotation channels) replaced by the equivalent
// triple of the same rotation, each angle wrapped into (-180, 180]: the same motion, written
// with a flip and wraps at every other frame.
void rewrite_odd_frames_as_equivalent(km::Clip& clip) {
  for (int f = 1; f < clip.frame_count; f += 2)
    for (const km::Joint& joint : clip.joints) {
      const std::vector<int> columns = rotation_columns(joint);
      if (columns.size() != 3) continue;
      std::array<double, 3> t{clip.value(f, columns[0]), clip.value(f, columns[1]), clip.value(f, columns[2])};
      t = ke::equivalent_triple(t);
      for (std::size_t k = 0; k < 3; ++k) clip.frame(f)[static_cast<std::size_t>(columns[k])] = wrap180(t[k]);
    }
}

class CmuRewritten : public ::testing::TestWithParam<const char*> {};

// (a) Every other frame's triples replaced by the equivalent triple of the same rotation, every
// angle wrapped into (-180, 180]: the same keys, Eq. 7 and position errors.
TEST_P(CmuRewritten, EquivalentTriplesGiveTheSameAnswer) {
  const fs::path original = cmu(GetParam());
  km::Clip clip = read_clip(original);
  rewrite_odd_frames_as_equivalent(clip);
  const fs::path rewritten = scratch(std::string("equivalent_") + GetParam());
  km::write_bvh_file(rewritten, clip);

  const nlohmann::json a = extract_json(original);
  const nlohmann::json b = extract_json(rewritten);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(a["keys"], b["keys"]);
  EXPECT_EQ(a["threshold"]["T"], b["threshold"]["T"]);
  const double size = extent(read_clip(original));
  EXPECT_NEAR(a["error"]["eq7"].get<double>(), b["error"]["eq7"].get<double>(), 1e-9);
  EXPECT_NEAR(a["error"]["position_mean"].get<double>(), b["error"]["position_mean"].get<double>(), 1e-9 * size);
  EXPECT_NEAR(a["error"]["position_max"].get<double>(), b["error"]["position_max"].get<double>(), 1e-9 * size);
  // The rewritten file is full of flips and wraps, and the filter says so.
  const nlohmann::json info = info_json(rewritten);
  EXPECT_GT(info["continuous_angles"]["flips_removed"].get<long long>(), clip.frame_count / 2);
}

// (d) A 3-frame glitch on a leaf joint: found where it was put, the T-pose still detected, the
// threshold within 10% and the keys within a few frames of the clean clip's.
TEST_P(CmuRewritten, AGlitchOnALeafJointChangesNothingThatMatters) {
  const fs::path original = cmu(GetParam());
  km::Clip clip = read_clip(original);
  // The last joint with rotation channels whose children are end sites only: a finger or a toe.
  int leaf = -1;
  for (int j = 0; j < static_cast<int>(clip.joints.size()); ++j) {
    const km::Joint& joint = clip.joints[static_cast<std::size_t>(j)];
    if (joint.is_end_site || rotation_columns(joint).empty()) continue;
    bool only_end_sites = true;
    for (int child : clip.children(j)) only_end_sites = only_end_sites && clip.joints[static_cast<std::size_t>(child)].is_end_site;
    if (only_end_sites) leaf = j;
  }
  ASSERT_GE(leaf, 0);
  const std::string leaf_name = clip.joints[static_cast<std::size_t>(leaf)].name;
  const std::vector<int> columns = rotation_columns(clip.joints[static_cast<std::size_t>(leaf)]);
  const int at = clip.frame_count / 2;
  for (int f = at; f < at + 3; ++f) clip.frame(f)[static_cast<std::size_t>(columns[0])] += 164.0;
  const fs::path glitched = scratch(std::string("glitch_") + GetParam());
  km::write_bvh_file(glitched, clip);

  const nlohmann::json info = info_json(glitched);
  const nlohmann::json clean_info = info_json(original);
  EXPECT_EQ(info["tpose_frame"], clean_info["tpose_frame"]);
  bool found = false;
  for (const nlohmann::json& g : info["glitches"])
    found = found || (g["joint"] == leaf_name && g["frame"] == at && g["frames"] == 3);
  EXPECT_TRUE(found) << info["glitches"].dump();
  EXPECT_EQ(info["glitches"].size(), clean_info["glitches"].size() + 1);

  const nlohmann::json a = extract_json(original);
  const nlohmann::json b = extract_json(glitched);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  EXPECT_EQ(a["settings"]["skip_leading_frames"], b["settings"]["skip_leading_frames"]);
  const double clean_threshold = a["threshold"]["D_T"].get<double>();
  EXPECT_NEAR(b["threshold"]["D_T"].get<double>(), clean_threshold, 0.1 * clean_threshold);
  const std::vector<int> clean_keys = a["keys"].get<std::vector<int>>();
  const std::vector<int> keys = b["keys"].get<std::vector<int>>();
  ASSERT_EQ(keys.size(), clean_keys.size());
  // Each key of the clean clip has one within a few frames, away from the glitch.
  int moved = 0;
  for (std::size_t k = 0; k < keys.size(); ++k) moved += std::abs(keys[k] - clean_keys[k]) > 5 ? 1 : 0;
  EXPECT_LE(moved, 2) << "keys moved by more than 5 frames";
}

// A kick (one leg's three joints swinging 320 degrees in 4 frames and back: faster than any
// leg, to show that no one-limb motion, however large, counts) and a glitch on both hands do not
// hide the T-pose frame: the untrimmed step rule would have taken either for motion as large as
// the T-pose's.
class CmuWithTPose : public ::testing::TestWithParam<const char*> {};

TEST_P(CmuWithTPose, TheTPoseSurvivesAFastKickAndAGlitch) {
  const fs::path original = cmu(GetParam());
  ASSERT_EQ(info_json(original)["tpose_frame"], 0);
  km::Clip clip = read_clip(original);
  const int at = clip.frame_count / 3;
  for (const char* leg : {"RightUpLeg", "RightLeg", "RightFoot"}) {
    const int joint = clip.find_joint(leg);
    ASSERT_GE(joint, 0) << leg;
    for (int column : rotation_columns(clip.joints[static_cast<std::size_t>(joint)]))
      for (int f = at; f <= at + 8; ++f) clip.frame(f)[static_cast<std::size_t>(column)] += 320.0 * (1.0 - std::abs(f - at - 4) / 4.0);
  }
  for (const char* name : {"LeftHand", "RightHand"}) {
    const int hand = clip.find_joint(name);
    ASSERT_GE(hand, 0) << name;
    for (int column : rotation_columns(clip.joints[static_cast<std::size_t>(hand)]))
      clip.frame(2 * at)[static_cast<std::size_t>(column)] += 170.0;
  }
  // The untrimmed mean step of the kick and of the glitch: more than half the T-pose's.
  std::vector<int> columns;
  for (const km::Joint& joint : clip.joints)
    for (int c : rotation_columns(joint)) columns.push_back(c);
  const auto mean_step = [&](int from) {
    double sum = 0.0;
    for (int c : columns) sum += std::abs(std::remainder(clip.value(from + 1, c) - clip.value(from, c), 360.0));
    return sum / static_cast<double>(columns.size());
  };
  EXPECT_GT(2.0 * mean_step(at), mean_step(0));
  EXPECT_GT(2.0 * mean_step(2 * at), mean_step(0));
  const fs::path kicked = scratch(std::string("kick_") + GetParam());
  km::write_bvh_file(kicked, clip);
  EXPECT_EQ(info_json(kicked)["tpose_frame"], 0);
}

// --euler-filter off keeps the file's numbers: the rewritten clip of (a) then gives other keys and
// a far larger Eq. 7 (every other frame's triple differs by 180 degrees in two channels from its
// neighbours), and info and extract say that the filter did not run.
TEST_P(CmuRewritten, WithoutTheFilterTheLongWayRoundComesBack) {
  km::Clip clip = read_clip(cmu(GetParam()));
  rewrite_odd_frames_as_equivalent(clip);
  const fs::path rewritten = scratch(std::string("unfiltered_") + GetParam());
  km::write_bvh_file(rewritten, clip);
  const nlohmann::json filtered = extract_json(rewritten);
  const nlohmann::json raw = extract_json(rewritten, "--euler-filter off");
  ASSERT_FALSE(filtered.empty());
  ASSERT_FALSE(raw.empty());
  EXPECT_TRUE(filtered["continuous_angles"]["filtered"].get<bool>());
  EXPECT_FALSE(raw["continuous_angles"]["filtered"].get<bool>());
  EXPECT_EQ(raw["continuous_angles"]["flips_removed"], 0);
  EXPECT_GT(raw["error"]["eq7"].get<double>(), filtered["error"]["eq7"].get<double>() + 1.0);
  EXPECT_NE(raw["keys"], filtered["keys"]);
  EXPECT_FALSE(info_json(rewritten).empty());
  const keyscope::test::CliRun info =
      keyscope::test::run_keyscope("info " + rewritten.string() + " --json --euler-filter off", false);
  ASSERT_EQ(info.code, 0);
  EXPECT_FALSE(nlohmann::json::parse(info.out)["continuous_angles"]["filtered"].get<bool>());
  EXPECT_EQ(keyscope::test::run_keyscope("extract " + rewritten.string() + " --euler-filter sideways", true).code, 2);
}

INSTANTIATE_TEST_SUITE_P(Cmu, CmuRewritten, ::testing::Values("01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"));
// The two clips of the cgspeed conversion, which put a T-pose before the motion.
INSTANTIATE_TEST_SUITE_P(Cmu, CmuWithTPose, ::testing::Values("01_01.bvh", "01_03.bvh"));


// The per-channel short way between keys, from the file's own numbers: an oracle of "linear
// interpolation of the continuous angles" that does not use the Euler filter.
km::PositionMatrix short_way_positions(const km::Clip& file, const std::vector<int>& keys) {
  km::Clip rebuilt = file;
  std::vector<char> rotation(static_cast<std::size_t>(file.channel_count), 0);
  for (const km::Joint& joint : file.joints)
    for (int c : rotation_columns(joint)) rotation[static_cast<std::size_t>(c)] = 1;
  for (std::size_t s = 0; s + 1 < keys.size(); ++s) {
    const int a = keys[s], b = keys[s + 1];
    for (int f = a + 1; f < b; ++f) {
      const double t = static_cast<double>(f - a) / (b - a);
      for (int c = 0; c < file.channel_count; ++c) {
        const double from = file.value(a, c);
        const double step = rotation[static_cast<std::size_t>(c)] != 0 ? wrap180(file.value(b, c) - from)
                                                                       : file.value(b, c) - from;
        rebuilt.frame(f)[static_cast<std::size_t>(c)] = from + t * step;
      }
    }
  }
  return km::world_positions_all_frames(rebuilt);
}

void expect_real_clip_extracts_well(const fs::path& path) {
  SCOPED_TRACE(path.filename().string());
  const nlohmann::json run = extract_json(path);
  ASSERT_FALSE(run.empty());
  // No Eq. 2 collapse: the threshold is not one outlier step, and the rules reach the count.
  EXPECT_GT(run["threshold"]["T"].get<int>(), 3);
  EXPECT_EQ(run["count_source"], "rules");
  // Eq. 7 is of continuous angles: the JSON says so.
  EXPECT_NE(run["error"]["eq7_channels"].get<std::string>().find("continuous"), std::string::npos);
  // Linear reconstruction's mean position error: within 2% of the short way between the same keys.
  const km::Clip file = read_clip(path);
  const std::vector<int> keys = run["keys"].get<std::vector<int>>();
  const km::PositionMatrix truth = km::world_positions_all_frames(file);
  const km::PositionMatrix short_way = short_way_positions(file, keys);
  double sum = 0.0;
  const Eigen::Index points = truth.cols() / 3;
  for (Eigen::Index f = 0; f < truth.rows(); ++f)
    for (Eigen::Index p = 0; p < points; ++p)
      sum += (truth.block<1, 3>(f, 3 * p) - short_way.block<1, 3>(f, 3 * p)).norm();
  const double oracle_mean = sum / static_cast<double>(truth.rows() * points);
  EXPECT_NEAR(run["error"]["position_mean"].get<double>(), oracle_mean, 0.02 * oracle_mean);
}

TEST(RealData, DebianClipsExtractWithoutCollapse) {
  for (const char* name : {"01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"}) expect_real_clip_extracts_well(cmu(name));
}

TEST(RealData, SecondStudioClipsExtractWithoutCollapse) {
  const std::vector<fs::path> clips = keyscope::test::bandai_namco_clips();
  SKIP_WITHOUT_BANDAI_NAMCO(clips);
  EXPECT_EQ(clips.size(), 12u);
  for (const fs::path& clip : clips) expect_real_clip_extracts_well(clip);
}

}  // namespace
