#include "keyscope/extract/chord_cost.hpp"

#include <algorithm>
#include <stdexcept>

namespace keyscope::extract {

namespace {
using RowMap = Eigen::Map<const Eigen::RowVectorXd>;
}

ChordCost::ChordCost(const ChannelMatrix& values, const std::vector<int>& columns)
    : frames_(static_cast<int>(values.rows())), columns_(static_cast<int>(columns.size())) {
  centred_.resize(frames_, columns_);
  for (int c = 0; c < columns_; ++c) {
    const int column = columns[c];
    if (column < 0 || column >= values.cols())
      throw std::invalid_argument("ChordCost: column " + std::to_string(column) + " out of range");
    centred_.col(c) = values.col(column);
  }
  build();
}

ChordCost::ChordCost(const ChannelMatrix& values)
    : frames_(static_cast<int>(values.rows())),
      columns_(static_cast<int>(values.cols())),
      centred_(values) {
  build();
}

void ChordCost::build() {
  if (frames_ > 0) centred_.rowwise() -= centred_.colwise().mean();
  sum_x_.setZero(frames_ + 1, columns_);
  sum_tx_.setZero(frames_ + 1, columns_);
  sum_xx_.assign(static_cast<size_t>(frames_) + 1, 0.0);
  for (int t = 0; t < frames_; ++t) {
    sum_x_.row(t + 1) = sum_x_.row(t) + centred_.row(t);
    sum_tx_.row(t + 1) = sum_tx_.row(t) + static_cast<double>(t) * centred_.row(t);
    sum_xx_[t + 1] = sum_xx_[t] + centred_.row(t).squaredNorm();
  }
}

double ChordCost::segment(int i, int j) const {
  const int h = j - i;  // the chord spans h frames; h - 1 of them are reconstructed
  if (h <= 1) return 0.0;
  const RowMap xi(row(i), columns_);
  const RowMap xj(row(j), columns_);
  // Sums over the interior u in [i+1, j-1].
  const auto sx = sum_x_.row(j) - sum_x_.row(i + 1);
  const auto stx = sum_tx_.row(j) - sum_tx_.row(i + 1);  // sum of u * x[u]
  const double sxx = sum_xx_[j] - sum_xx_[i + 1];
  const Eigen::RowVectorXd d = xj - xi;
  const double hd = static_cast<double>(h);
  // chord(u) = x_i + s_u d with s_u = (u - i) / h; sum s_u = (h-1)/2, sum s_u^2 = (h-1)(2h-1)/(6h).
  // sum |x_u - chord(u)|^2 = sxx - 2 sum x_u . chord(u) + sum |chord(u)|^2.
  const Eigen::RowVectorXd s_weighted = (stx - static_cast<double>(i) * sx) / hd;  // sum s_u x_u
  const double cross = xi.dot(sx) + d.dot(s_weighted);
  const double chord_sq = (hd - 1.0) * xi.squaredNorm() + (hd - 1.0) * xi.dot(d) +
                          (hd - 1.0) * (2.0 * hd - 1.0) / (6.0 * hd) * d.squaredNorm();
  return std::max(0.0, sxx - 2.0 * cross + chord_sq);
}

double ChordCost::interior_line_fit(int i, int j) const {
  const int first = i + 1;
  const int n = j - i - 1;  // interior frames
  if (n <= 2) return 0.0;
  const double nd = static_cast<double>(n);
  const auto sx = sum_x_.row(j) - sum_x_.row(first);
  // Time measured from the first interior frame: sum tau x, sum tau = n(n-1)/2,
  // sum (tau - mean)^2 = n(n^2-1)/12.
  const Eigen::RowVectorXd stx =
      sum_tx_.row(j) - sum_tx_.row(first) - static_cast<double>(first) * sx;
  const double sxx = sum_xx_[j] - sum_xx_[first];
  const double mean_tau = (nd - 1.0) / 2.0;
  const double var_tau = nd * (nd * nd - 1.0) / 12.0;
  const Eigen::RowVectorXd cov = stx - mean_tau * sx;
  return std::max(0.0, sxx - sx.squaredNorm() / nd - cov.squaredNorm() / var_tau);
}

double ChordCost::key_set(const KeySet& keys) const {
  double total = 0.0;
  for (size_t k = 1; k < keys.size(); ++k) total += segment(keys[k - 1], keys[k]);
  return total;
}

double ChordCost::key_set_direct(const KeySet& keys) const {
  double total = 0.0;
  for (size_t k = 1; k < keys.size(); ++k) {
    const int i = keys[k - 1];
    const int j = keys[k];
    const RowMap xi(row(i), columns_);
    const RowMap xj(row(j), columns_);
    for (int u = i + 1; u < j; ++u) {
      const double s = static_cast<double>(u - i) / static_cast<double>(j - i);
      total += (RowMap(row(u), columns_) - ((1.0 - s) * xi + s * xj)).squaredNorm();
    }
  }
  return total;
}

}  // namespace keyscope::extract
