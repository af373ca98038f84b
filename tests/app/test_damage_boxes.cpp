// The pixel boxes under the host's partial redraws (viewer/damage_boxes.hpp), without GL: the
// merging of many damaged boxes into few disjoint ones, a box with a hole cut out.
#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <vector>

#include "viewer/damage_boxes.hpp"

namespace kv = keyscope::viewer;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

long long total_area(const std::vector<kv::PixelBox>& boxes) {
  long long area = 0;
  for (const kv::PixelBox& b : boxes) area += b.area();
  return area;
}

}  // namespace

// The damage boxes' merging on many small boxes (glyph-sized, in rows, some overlapping, some far
// apart): every pixel of them is covered, no two results overlap, the count stays capped, and
// boxes in reach of each other become one.
TEST(DamageBoxes, MergedBoxesCoverEveryDamagedPixelWithoutOverlap) {
  std::mt19937 random(7);
  std::uniform_int_distribution<int> x(0, kWidth - 40), y(0, kHeight - 40), size(1, 40);
  for (const std::size_t cap : {std::size_t{1}, std::size_t{5}, std::size_t{24}}) {
    for (const int count : {1, 7, 60, 400, 3000}) {
      std::vector<kv::PixelBox> damaged;
      for (int i = 0; i < count; ++i) {
        const int x0 = x(random), y0 = y(random);
        damaged.push_back({x0, y0, x0 + size(random), y0 + size(random)});
      }
      damaged.push_back({});  // an empty box is ignored
      const std::vector<kv::PixelBox> merged = kv::merge_damage_boxes(damaged, cap);
      ASSERT_LE(merged.size(), cap);
      ASSERT_FALSE(merged.empty());
      for (std::size_t i = 0; i < merged.size(); ++i) {
        EXPECT_FALSE(merged[i].empty());
        for (std::size_t j = i + 1; j < merged.size(); ++j)
          EXPECT_FALSE(merged[i].overlaps(merged[j])) << "boxes " << i << " and " << j << " overlap";
      }
      // The results do not overlap, so a box is covered when its parts in them add up to it.
      for (const kv::PixelBox& box : damaged) {
        long long covered = 0;
        for (const kv::PixelBox& m : merged) covered += box.intersect(m).area();
        EXPECT_EQ(covered, box.area()) << "a damaged box is not covered (cap " << cap << ", " << count << " boxes)";
      }
    }
  }
  // Two glyphs side by side become one box; a box across the window stays apart.
  const std::vector<kv::PixelBox> near_far =
      kv::merge_damage_boxes({{100, 100, 110, 116}, {111, 100, 121, 116}, {1000, 600, 1010, 616}}, 24);
  ASSERT_EQ(near_far.size(), 2u);
  EXPECT_EQ(near_far[0], (kv::PixelBox{100, 100, 121, 116}));
  EXPECT_EQ(near_far[1], (kv::PixelBox{1000, 600, 1010, 616}));
  // Two thin lines that cross are covered without overlap and without the window they span.
  const std::vector<kv::PixelBox> crossing = kv::merge_damage_boxes({{0, 500, 1280, 502}, {600, 0, 602, 720}}, 24);
  long long crossing_area = 0;
  for (std::size_t i = 0; i < crossing.size(); ++i) {
    crossing_area += crossing[i].area();
    for (std::size_t j = i + 1; j < crossing.size(); ++j) EXPECT_FALSE(crossing[i].overlaps(crossing[j]));
  }
  EXPECT_LT(crossing_area, kWidth * kHeight / 10);
  for (const kv::PixelBox& line : {kv::PixelBox{0, 500, 1280, 502}, kv::PixelBox{600, 0, 602, 720}}) {
    long long covered = 0;
    for (const kv::PixelBox& m : crossing) covered += line.intersect(m).area();
    EXPECT_EQ(covered, line.area());
  }
}

// A box without a hole: the pieces cover exactly the box's pixels outside the hole, once each.
TEST(DamageBoxes, SubtractingAHoleLeavesTheRestOnce) {
  const kv::PixelBox screen{0, 0, 100, 80};
  for (const kv::PixelBox& hole : {kv::PixelBox{20, 10, 60, 50}, kv::PixelBox{-5, -5, 30, 200},
                                   kv::PixelBox{90, 70, 150, 150}, kv::PixelBox{0, 0, 100, 80}}) {
    std::vector<kv::PixelBox> pieces;
    kv::subtract_box(screen, hole, pieces);
    EXPECT_LE(pieces.size(), 4u);
    EXPECT_EQ(total_area(pieces), screen.area() - screen.intersect(hole).area());
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      EXPECT_FALSE(pieces[i].empty());
      EXPECT_FALSE(pieces[i].overlaps(hole));
      EXPECT_EQ(pieces[i].intersect(screen), pieces[i]) << "a piece outside the box";
      for (std::size_t j = i + 1; j < pieces.size(); ++j) EXPECT_FALSE(pieces[i].overlaps(pieces[j]));
    }
  }
  // A hole that misses the box leaves it whole; an empty box gives nothing.
  std::vector<kv::PixelBox> pieces;
  kv::subtract_box(screen, {200, 200, 210, 210}, pieces);
  ASSERT_EQ(pieces.size(), 1u);
  EXPECT_EQ(pieces[0], screen);
  pieces.clear();
  kv::subtract_box({}, {0, 0, 10, 10}, pieces);
  EXPECT_TRUE(pieces.empty());
}
