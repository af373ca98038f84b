// `--pin` end to end: every command that chooses keys keeps the pinned frames; the exact optimum
// and the budget as forced keys at their count, the other methods by adding them, and the JSON
// says which keys are pinned, how, and the count asked. Runs the built executable on CMU 01_01.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace fs = std::filesystem;

namespace {

using keyscope::test::cmu;

const std::string kClip = cmu("01_01.bvh");

nlohmann::json extract_json(const std::string& args) {
  const keyscope::test::CliRunApart run = keyscope::test::run_keyscope_apart("extract " + kClip + " --json - " + args);
  EXPECT_EQ(run.code, 0) << args << "\n" << run.err;
  return run.code == 0 ? nlohmann::json::parse(run.out) : nlohmann::json();
}

std::vector<int> keys_of(const nlohmann::json& json) { return json["keys"].get<std::vector<int>>(); }

bool holds(const std::vector<int>& keys, const std::vector<int>& pins) {
  return std::all_of(pins.begin(), pins.end(), [&](int p) { return std::binary_search(keys.begin(), keys.end(), p); });
}

TEST(CliPins, TheOptimumKeepsItsCountAndHoldsThePins) {
  const nlohmann::json free = extract_json("--method optimal --keys 20");
  const nlohmann::json pinned = extract_json("--method optimal --keys 20 --pin 350,120,0,120");
  ASSERT_FALSE(free.is_null());
  ASSERT_FALSE(pinned.is_null());
  EXPECT_FALSE(free.contains("pinned"));  // without --pin the output is what it always was
  EXPECT_EQ(pinned["pinned"], nlohmann::json({0, 120, 350}));  // sorted, repeats merged
  EXPECT_EQ(pinned["pin_mode"], "forced");
  EXPECT_EQ(pinned["key_count_asked"], 20);
  EXPECT_EQ(pinned["key_count"], 20);
  EXPECT_TRUE(holds(keys_of(pinned), {0, 120, 350}));
  // The pins are not in the free optimum, so they cost: never less than the free optimum.
  ASSERT_FALSE(holds(keys_of(free), {120, 350}));
  EXPECT_GT(pinned["error"]["eq7_sum_squared"].get<double>(), free["error"]["eq7_sum_squared"].get<double>());
}

TEST(CliPins, IsodataAndTheOtherMethodsAddThePinsToTheirKeys) {
  for (const std::string method : {"isodata", "uniform", "saliency", "minimax", "simplify", "kmeans"}) {
    const nlohmann::json free = extract_json("--method " + method + " --keys 12");
    const nlohmann::json pinned = extract_json("--method " + method + " --keys 12 --pin 5,200");
    ASSERT_FALSE(pinned.is_null()) << method;
    std::vector<int> expected = keys_of(free);
    expected.insert(expected.end(), {5, 200});
    std::sort(expected.begin(), expected.end());
    expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
    EXPECT_EQ(keys_of(pinned), expected) << method;
    EXPECT_EQ(pinned["key_count"], expected.size()) << method;
    EXPECT_EQ(pinned["pin_mode"], "added") << method;
    // ISODATA chooses its own count: none was asked.
    if (method == "isodata") EXPECT_TRUE(pinned["key_count_asked"].is_null());
    else EXPECT_EQ(pinned["key_count_asked"], 12) << method;
  }
}

TEST(CliPins, TheBudgetHoldsThePinsAndStillMeetsTheTolerance) {
  const nlohmann::json free = extract_json("--max-error 3cm");
  const nlohmann::json pinned = extract_json("--max-error 3cm --pin 77,301");
  ASSERT_FALSE(pinned.is_null());
  EXPECT_EQ(pinned["method"], "budget");
  EXPECT_EQ(pinned["pin_mode"], "forced");
  EXPECT_TRUE(pinned["key_count_asked"].is_null());
  EXPECT_TRUE(holds(keys_of(pinned), {77, 301}));
  EXPECT_LE(pinned["error"]["position_max_cm"].get<double>(), 3.0);
  ASSERT_FALSE(free.is_null());
  EXPECT_FALSE(holds(keys_of(free), {77, 301})) << "the pins are not keys of the free budget";
}

TEST(CliPins, CompareTableBatchAndReduceTakeThePins) {
  const keyscope::test::CliRunApart compare =
      keyscope::test::run_keyscope_apart("compare " + kClip + " --keys 15 --pin 111 --json -");
  ASSERT_EQ(compare.code, 0) << compare.err;
  const nlohmann::json json = nlohmann::json::parse(compare.out);
  for (const nlohmann::json& method : json["counts"][0]["methods"]) {
    EXPECT_TRUE(holds(method["keys"].get<std::vector<int>>(), {111})) << method["method"];
    EXPECT_EQ(method["pinned"], nlohmann::json({111})) << method["method"];
  }
  const keyscope::test::CliRunApart table =
      keyscope::test::run_keyscope_apart("table " + kClip + " --method optimal --keys 9 --pin 111");
  EXPECT_EQ(table.code, 0) << table.err;

  const fs::path out = fs::temp_directory_path() / "keyscope_cli_pins";
  fs::remove_all(out);
  fs::create_directories(out);
  const keyscope::test::CliRunApart batch = keyscope::test::run_keyscope_apart(
      "batch " + kClip + " --out " + out.string() + " --method optimal --keys 9 --pin 111 --progress never");
  ASSERT_EQ(batch.code, 0) << batch.err;
  std::ifstream batch_json(out / "01_01.json");
  const nlohmann::json batched = nlohmann::json::parse(batch_json);
  EXPECT_EQ(batched["key_count"], 9);
  EXPECT_TRUE(holds(keys_of(batched), {111}));

  const keyscope::test::CliRunApart reduce = keyscope::test::run_keyscope_apart(
      "reduce " + kClip + " --out " + (out / "reduced.bvh").string() + " --method optimal --keys 9 --pin 111");
  ASSERT_EQ(reduce.code, 0) << reduce.err;
  std::ifstream reduce_json(out / "reduced.keys.json");  // beside the BVH
  const nlohmann::json reduced = nlohmann::json::parse(reduce_json);
  EXPECT_TRUE(holds(keys_of(reduced), {111}));
  EXPECT_EQ(reduced["pinned"], nlohmann::json({111}));
}

}  // namespace
