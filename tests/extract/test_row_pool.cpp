// RowPool (extract/src/isodata_detail.hpp): the rows ISODATA keeps cluster statistics in, handed
// out by index, recycled last in first out, grown by doubling without losing a row's values.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "isodata_detail.hpp"

namespace kd = keyscope::extract::detail;

namespace {

TEST(RowPool, AllocatesOnFirstUseAndRecyclesTheLastReleasedRowFirst) {
  kd::RowPool pool(3, 4);
  EXPECT_EQ(pool.capacity(), 0u);  // nothing allocated before a row is asked for
  const int a = pool.acquire();
  const int b = pool.acquire();
  const int c = pool.acquire();
  EXPECT_EQ(pool.capacity(), 4u);
  EXPECT_EQ((std::set<int>{a, b, c}).size(), 3u);
  EXPECT_EQ(pool.handed_out(), 3u);
  pool.release(a);
  pool.release(c);
  EXPECT_EQ(pool.handed_out(), 1u);
  EXPECT_EQ(pool.acquire(), c);
  EXPECT_EQ(pool.acquire(), a);
  const int fresh = pool.acquire();  // none left to recycle: the next unused row
  EXPECT_EQ((std::set<int>{a, b, c, fresh}).size(), 4u);
  EXPECT_EQ(pool.handed_out(), 4u);
  EXPECT_EQ(pool.capacity(), 4u);
}

TEST(RowPool, GrowingByDoublingKeepsEveryRowsValues) {
  constexpr int kWidth = 5;
  kd::RowPool pool(kWidth, 2);
  std::vector<int> rows;
  for (int i = 0; i < 37; ++i) {
    rows.push_back(pool.acquire());
    double* row = pool.row(rows.back());
    for (int k = 0; k < kWidth; ++k) row[k] = 100.0 * i + k;
  }
  EXPECT_EQ(pool.capacity(), 64u);  // 2, 4, ..., 64
  for (int i = 0; i < 37; ++i) {
    const double* row = pool.row(rows[static_cast<std::size_t>(i)]);
    for (int k = 0; k < kWidth; ++k) ASSERT_EQ(row[k], 100.0 * i + k) << "row " << i << ", value " << k;
  }
  // Rows do not overlap: consecutive indices are one row width apart.
  EXPECT_EQ(pool.row(1) - pool.row(0), kWidth);
}

TEST(RowPool, AZeroFirstCapacityStillGivesARow) {
  kd::RowPool pool(2, 0);
  const int row = pool.acquire();
  EXPECT_GE(pool.capacity(), 1u);
  pool.row(row)[0] = 1.5;
  pool.row(row)[1] = -2.5;
  EXPECT_EQ(pool.row(row)[0], 1.5);
  EXPECT_EQ(pool.row(row)[1], -2.5);
}

}  // namespace
