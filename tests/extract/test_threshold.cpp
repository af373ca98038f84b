#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "keyscope/extract/threshold.hpp"

namespace ke = keyscope::extract;

namespace {

double brute_dispersion(std::vector<double> values, int T, ke::Dispersion dispersion) {
  std::sort(values.begin(), values.end(), std::greater<>());
  auto delta = [&](int begin, int end) {
    double mean = 0.0;
    for (int i = begin; i < end; ++i) mean += values[static_cast<std::size_t>(i)];
    mean /= (end - begin);
    double ssd = 0.0;
    for (int i = begin; i < end; ++i)
      ssd += (values[static_cast<std::size_t>(i)] - mean) * (values[static_cast<std::size_t>(i)] - mean);
    if (dispersion == ke::Dispersion::Within) return ssd;
    return dispersion == ke::Dispersion::Variance ? ssd / (end - begin) : std::sqrt(ssd) / (end - begin);
  };
  return delta(0, T) + delta(T, static_cast<int>(values.size()));
}

}  // namespace

TEST(Threshold, Eq2OnAHandMadeDifFindsTheKnownT) {
  // Three large steps among small ones: the split after the third largest value is the minimum.
  const std::vector<double> dif{1.0, 10.0, 1.2, 0.8, 10.5, 1.1, 0.9, 9.5, 1.0, 1.05};
  for (ke::Dispersion dispersion : {ke::Dispersion::Within, ke::Dispersion::Variance, ke::Dispersion::Printed}) {
    const ke::Threshold t = ke::adaptive_threshold(dif, dispersion);
    EXPECT_EQ(t.T, 3);
    EXPECT_DOUBLE_EQ(t.D_T, 9.5);
    EXPECT_EQ(t.pair_frame, 7);
    ASSERT_EQ(t.curve.size(), dif.size() - 1);
    for (int T = 1; T < static_cast<int>(dif.size()); ++T)
      EXPECT_NEAR(t.curve[static_cast<std::size_t>(T - 1)], brute_dispersion(dif, T, dispersion), 1e-9);
    EXPECT_EQ(t.order.front(), 4);
  }
}

TEST(Threshold, TheTwoReadingsDifferWhereClassSizesDiffer) {
  // A long tail of moderate values above a flat floor: the printed reading (sqrt(ssd) / size)
  // charges a small class less than the variance reading (ssd / size) does, so it cuts after
  // fewer of the top values: the two minima lie at different T (1 and 12 by the brute-force
  // curves), each the minimum of its own curve.
  std::vector<double> dif;
  for (int i = 0; i < 200; ++i) dif.push_back(1.0 + 0.01 * (i % 7));
  for (int i = 0; i < 30; ++i) dif.push_back(3.0 + 0.5 * i);
  const ke::Threshold variance = ke::adaptive_threshold(dif, ke::Dispersion::Variance);
  const ke::Threshold printed = ke::adaptive_threshold(dif, ke::Dispersion::Printed);
  for (const ke::Threshold* t : {&variance, &printed}) {
    const ke::Dispersion dispersion = t == &variance ? ke::Dispersion::Variance : ke::Dispersion::Printed;
    int brute_T = 1;
    for (int T = 1; T < static_cast<int>(dif.size()); ++T) {
      const double brute = brute_dispersion(dif, T, dispersion);
      EXPECT_NEAR(t->curve[static_cast<std::size_t>(T - 1)], brute, 1e-9);
      if (brute < brute_dispersion(dif, brute_T, dispersion) - 1e-12) brute_T = T;
    }
    EXPECT_EQ(t->T, brute_T) << "each reading's T is its own curve's minimum";
  }
  EXPECT_NE(variance.T, printed.T);
  EXPECT_LT(printed.T, variance.T) << "the printed reading keeps the smaller upper class";
}

TEST(Threshold, ALongTailPullsTheLiteralReadingsToTheTopValues) {
  // Steps falling off smoothly from a few large ones, as in the CMU clips: a class of one or a
  // few values has almost no dispersion, so the literal readings cut after the top value(s); the
  // within-class reading (2-means) keeps the whole large-step tail together (docs/paper-readings.md).
  std::vector<double> dif;
  for (int i = 0; i < 400; ++i) dif.push_back(0.5 + 0.2 * std::sin(i) + 12.0 * std::exp(-i / 15.0));
  EXPECT_EQ(ke::adaptive_threshold(dif, ke::Dispersion::Printed).T, 1);
  EXPECT_EQ(ke::adaptive_threshold(dif, ke::Dispersion::Variance).T, 3);
  EXPECT_EQ(ke::adaptive_threshold(dif, ke::Dispersion::Within).T, 17);
}

TEST(Threshold, DegenerateDifs) {
  EXPECT_EQ(ke::adaptive_threshold({}, ke::Dispersion::Variance).T, 0);
  const ke::Threshold one = ke::adaptive_threshold({4.0}, ke::Dispersion::Variance);
  EXPECT_EQ(one.T, 1);
  EXPECT_DOUBLE_EQ(one.D_T, 4.0);
  const ke::Threshold flat = ke::adaptive_threshold(std::vector<double>(9, 0.0), ke::Dispersion::Variance);
  EXPECT_EQ(flat.T, 1);
  EXPECT_DOUBLE_EQ(flat.D_T, 0.0);
}
