#include "keyscope/extract/threshold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace keyscope::extract {
namespace {

// NaN sorts last (as the smallest value) so the comparison stays a strict weak order.
double sort_key(double value) { return std::isnan(value) ? -std::numeric_limits<double>::infinity() : value; }

}  // namespace

Threshold adaptive_threshold(const std::vector<double>& dif, Dispersion dispersion) {
  Threshold result;
  const std::size_t m = dif.size();
  // Descending, ties by the lower index: a strict total order on (key, index), so an unstable
  // sort of the pairs gives exactly the stable sort's order, without its buffer and with the
  // keys next to their indices.
  std::vector<std::pair<double, int>> keyed(m);
  for (std::size_t i = 0; i < m; ++i) keyed[i] = {sort_key(dif[i]), static_cast<int>(i)};
  std::sort(keyed.begin(), keyed.end(), [](const std::pair<double, int>& a, const std::pair<double, int>& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });
  result.order.resize(m);
  for (std::size_t i = 0; i < m; ++i) result.order[i] = keyed[i].second;
  if (m == 0) return result;
  if (m == 1) {
    result.T = 1;
    result.D_T = dif[0];
    result.pair_frame = 0;
    return result;
  }

  double mean = 0.0;
  for (double d : dif) mean += d;
  mean /= static_cast<double>(m);
  // prefix[k] = sum of the first k sorted (shifted) values, prefix2[k] of their squares.
  std::vector<double> prefix(m + 1, 0.0), prefix2(m + 1, 0.0);
  for (std::size_t k = 0; k < m; ++k) {
    const double v = dif[static_cast<std::size_t>(result.order[k])] - mean;
    prefix[k + 1] = prefix[k] + v;
    prefix2[k + 1] = prefix2[k] + v * v;
  }
  // Sum of squared deviations from the class mean of sorted values [begin, end).
  auto ssd = [&](std::size_t begin, std::size_t end) {
    const double n = static_cast<double>(end - begin);
    const double s = prefix[end] - prefix[begin];
    const double s2 = prefix2[end] - prefix2[begin];
    return std::max(0.0, s2 - s * s / n);
  };
  // Eq. 2 (§2). As printed, delta^2 = 1/T * sqrt(sum (D_i - mean)): the sum of plain deviations
  // is 0, so a square is missing. Within reads delta^2 as the class's sum of squared deviations
  // (two-class clustering of Dif), Variance as the class variance, Printed keeps the printed
  // 1/T and sqrt with the square restored.
  auto delta2 = [&](std::size_t begin, std::size_t end) {
    const double n = static_cast<double>(end - begin);
    switch (dispersion) {
      case Dispersion::Within: return ssd(begin, end);
      case Dispersion::Variance: return ssd(begin, end) / n;
      case Dispersion::Printed: break;
    }
    return std::sqrt(ssd(begin, end)) / n;
  };
  result.curve.resize(m - 1);
  std::size_t best = 1;
  for (std::size_t t = 1; t < m; ++t) {
    result.curve[t - 1] = delta2(0, t) + delta2(t, m);
    if (result.curve[t - 1] < result.curve[best - 1]) best = t;  // first minimum wins ties
  }
  result.T = static_cast<int>(best);
  result.pair_frame = result.order[best - 1];
  result.D_T = dif[static_cast<std::size_t>(result.pair_frame)];
  return result;
}

}  // namespace keyscope::extract
