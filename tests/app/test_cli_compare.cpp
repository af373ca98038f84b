// `keyscope compare` end to end: every method at the paper's count floor(N/25)+2 and at
// 2%, 4% and 8% of the frames, E, position mean and max, the squared error over the optimum's;
// and `keyscope table --method`.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace {

using keyscope::test::cmu;
using keyscope::test::CliRun;
using keyscope::test::run_keyscope;

const std::vector<std::string> kCountMethods{"uniform", "saliency", "optimal", "minimax", "simplify", "kmeans"};

nlohmann::json compare_json(const std::string& args) {
  const CliRun run = run_keyscope("compare " + args + " --json -", false);
  EXPECT_EQ(run.code, 0);
  return nlohmann::json::parse(run.out);
}

// A method entry's own claims hold: sorted unique keys with both ends, the asked count, Eq. 7 =
// log10(sum / N), the ratio its sum over the optimum's.
void check_entry(const nlohmann::json& entry, int frames, int count, double optimal_sum, double optimal_position_sum) {
  const std::string name = entry["method"];
  const auto keys = entry["keys"].get<std::vector<int>>();
  if (name != "isodata") {
    EXPECT_EQ(static_cast<int>(keys.size()), count) << name;
  }
  EXPECT_EQ(entry["key_count"], keys.size()) << name;
  ASSERT_GE(keys.size(), 2u) << name;
  EXPECT_EQ(keys.front(), 0) << name;
  EXPECT_EQ(keys.back(), frames - 1) << name;
  EXPECT_TRUE(std::is_sorted(keys.begin(), keys.end()) && std::adjacent_find(keys.begin(), keys.end()) == keys.end()) << name;
  const auto& error = entry["error"];
  const double sum = error["eq7_sum_squared"];
  EXPECT_NEAR(error["eq7"].get<double>(), std::log10(sum / frames), 1e-9) << name;
  EXPECT_GE(error["position_max_cm"].get<double>(), error["position_mean_cm"].get<double>()) << name;
  EXPECT_GT(error["position_mean_cm"].get<double>(), 0.0) << name;
  ASSERT_TRUE(entry["ratio_to_optimal"].is_number()) << name;
  const double ratio = entry["ratio_to_optimal"];
  EXPECT_NEAR(ratio, sum / optimal_sum, 1e-9 * ratio) << name;
  if (name == "optimal") {
    EXPECT_DOUBLE_EQ(ratio, 1.0);
  }
  // The optimum is exact for linear reconstruction: nothing beats it (rounding aside).
  EXPECT_GE(ratio, 1.0 - 1e-9) << name << " at " << count;
  // Nor the world positions' optimum on its own objective (positions interpolated linearly).
  ASSERT_TRUE(entry["position_ratio_to_optimal"].is_number()) << name;
  const double position_sum = entry["position_chord_sum_squared"];
  EXPECT_NEAR(entry["position_ratio_to_optimal"].get<double>(), position_sum / optimal_position_sum, 1e-9 * position_sum / optimal_position_sum) << name;
  EXPECT_GE(position_sum, optimal_position_sum * (1.0 - 1e-9)) << name << " at " << count;
}

TEST(CliCompare, EveryMethodAtThePapersCountAndTwoFourEightPercent) {
  const auto json = compare_json(cmu("01_01.bvh"));
  const int frames = 2752;
  EXPECT_EQ(json["frames"], frames);
  EXPECT_EQ(json["interpolation"], "linear");
  ASSERT_EQ(json["counts"].size(), 4u);
  const std::vector<std::pair<std::string, int>> expected{
      {"floor(N/25)+2", frames / 25 + 2}, {"2%", 55}, {"4%", 110}, {"8%", 220}};
  for (std::size_t b = 0; b < expected.size(); ++b) {
    const auto& block = json["counts"][b];
    EXPECT_EQ(block["label"], expected[b].first);
    EXPECT_EQ(block["key_count"], expected[b].second);
    std::vector<std::string> names;
    for (const auto& entry : block["methods"]) {
      names.push_back(entry["method"]);
      check_entry(entry, frames, block["key_count"], block["optimal_sum_squared"], block["optimal_position_sum_squared"]);
    }
    EXPECT_EQ(names, kCountMethods);
    const auto position_keys = block["optimal_position_keys"].get<std::vector<int>>();
    EXPECT_EQ(static_cast<int>(position_keys.size()), expected[b].second);
    EXPECT_TRUE(std::is_sorted(position_keys.begin(), position_keys.end()));
  }
  // More keys, a smaller optimum.
  EXPECT_GT(json["counts"][1]["optimal_sum_squared"].get<double>(), json["counts"][2]["optimal_sum_squared"].get<double>());
  EXPECT_GT(json["counts"][2]["optimal_sum_squared"].get<double>(), json["counts"][3]["optimal_sum_squared"].get<double>());
  // ISODATA at the count it finds, against the optimum at that count.
  const auto& isodata = json["isodata"];
  EXPECT_EQ(isodata["method"], "isodata");
  check_entry(isodata, frames, isodata["key_count"], isodata["optimal_sum_squared"], isodata["optimal_position_sum_squared"]);
}

TEST(CliCompare, ErrorIsWhatExtractWrites) {
  const auto json = compare_json(cmu("Boxing_Toes.bvh") + " --keys 40");
  ASSERT_EQ(json["counts"].size(), 1u);
  EXPECT_EQ(json["counts"][0]["label"], "--keys");
  EXPECT_EQ(json["counts"][0]["key_count"], 40);
  for (const auto& entry : json["counts"][0]["methods"]) {
    check_entry(entry, 3069, 40, json["counts"][0]["optimal_sum_squared"], json["counts"][0]["optimal_position_sum_squared"]);
    if (entry["method"] != "simplify" && entry["method"] != "optimal") continue;
    const CliRun run = run_keyscope("extract " + cmu("Boxing_Toes.bvh") + " --method " + entry["method"].get<std::string>() +
                                        " --keys 40 --json -", false);
    ASSERT_EQ(run.code, 0);
    const auto extract = nlohmann::json::parse(run.out);
    EXPECT_EQ(entry["keys"], extract["keys"]);
    EXPECT_EQ(entry["error"], extract["error"]);
  }
}

TEST(CliCompare, HumanTableHasEveryCountAndMethod) {
  const CliRun run = run_keyscope("compare " + cmu("01_01.bvh"), false);
  ASSERT_EQ(run.code, 0);
  for (const char* heading : {"112 key-frames (floor(N/25)+2)", "55 key-frames (2%)", "110 key-frames (4%)",
                              "220 key-frames (8%)", "the count ISODATA finds", "sq/optimal", "pos sq/opt", "pos max (cm)"})
    EXPECT_NE(run.out.find(heading), std::string::npos) << heading << "\n" << run.out;
  for (const std::string& name : kCountMethods) {
    std::size_t rows = 0;
    for (std::size_t at = run.out.find("  " + name + " "); at != std::string::npos; at = run.out.find("  " + name + " ", at + 1)) ++rows;
    EXPECT_EQ(rows, 4u) << name;
  }
  // The optimum's row reads 1.000 in every block.
  std::size_t ones = 0;
  for (std::size_t at = run.out.find("  optimal "); at != std::string::npos; at = run.out.find("  optimal ", at + 1))
    ones += run.out.substr(at, run.out.find('\n', at) - at).find(" 1.000 ") != std::string::npos;
  EXPECT_EQ(ones, 4u);
}

// `keyscope table --method`: any registered method where ISODATA is; at ISODATA's own
// count the optimum's E is never above ISODATA's.
TEST(CliTable, MethodByName) {
  const auto rows = [](const std::string& args) {
    const CliRun run = run_keyscope("table " + cmu("01_01.bvh") + " " + cmu("Boxing_Toes.bvh") + " " + args + " --json -", false);
    EXPECT_EQ(run.code, 0);
    return nlohmann::json::parse(run.out);
  };
  const auto isodata = rows("");
  const auto optimal = rows("--method optimal");
  const auto fixed = rows("--method simplify --keys 40");
  ASSERT_EQ(isodata.size(), 2u);
  ASSERT_EQ(optimal.size(), 2u);
  ASSERT_EQ(fixed.size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    EXPECT_EQ(isodata[r]["method"], "isodata");
    EXPECT_EQ(optimal[r]["method"], "optimal");
    EXPECT_EQ(optimal[r]["key_frames"], isodata[r]["key_frames"]);
    EXPECT_LE(optimal[r]["eq7"].get<double>(), isodata[r]["eq7"].get<double>() + 1e-12);
    EXPECT_EQ(fixed[r]["method"], "simplify");
    EXPECT_EQ(fixed[r]["key_frames"], 40);
  }
  const CliRun text = run_keyscope("table " + cmu("01_01.bvh") + " --method uniform", false);
  EXPECT_EQ(text.code, 0);
  EXPECT_NE(text.out.find("Method uniform"), std::string::npos) << text.out;
  EXPECT_EQ(run_keyscope("table " + cmu("01_01.bvh") + " --method nonsense", false).code, 2);
}

TEST(CliCompare, BadInputExitsTwo) {
  EXPECT_EQ(run_keyscope("compare " + cmu("01_01.bvh") + " --dispersion nope", false).code, 2);
  EXPECT_EQ(run_keyscope("compare " + cmu("01_01.bvh") + " --keys 0", false).code, 2);
  EXPECT_EQ(run_keyscope("compare /nonexistent.bvh", false).code, 2);
}

}  // namespace
