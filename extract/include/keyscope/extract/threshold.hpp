#pragma once
// Eq. 2, the adaptive threshold: Dif sorted in descending order is cut into two classes at every
// T; the T with the least summed dispersion gives the threshold D_T.

#include <vector>

#include "keyscope/extract/settings.hpp"

namespace keyscope::extract {

struct Threshold {
  std::vector<int> order;      // indices into Dif, by descending value (ties: lower index first)
  // curve[T - 1] = delta_1^2 + delta_2^2 for T = 1 .. M-1 (M = |Dif|): class 1 holds the T largest
  // values, class 2 the rest. Picture 1 plots this against T. Empty when M < 2.
  std::vector<double> curve;
  int T = 0;                   // 1-based; the first T of the minimum (0 when Dif is empty)
  double D_T = 0.0;            // the T-th largest value of Dif: the threshold
  int pair_frame = -1;         // i (0-based) with D_T = sim(F_i, F_i+1), the pair Eq. 4 and 5 use
};

// O(M log M): one sort, then prefix sums of the sorted values and their squares give each class's
// sum of squared deviations in O(1) per T. Values are shifted by their mean first so the prefix
// sums do not cancel. With M == 1 the one value is the threshold (T = 1, no curve).
Threshold adaptive_threshold(const std::vector<double>& dif, Dispersion dispersion);

}  // namespace keyscope::extract
