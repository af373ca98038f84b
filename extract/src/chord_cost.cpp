#include "keyscope/extract/chord_cost.hpp"

#include <algorithm>
#include <cstddef>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <stdexcept>

#include "row_products.hpp"


namespace keyscope::extract {

namespace {
using RowMap = Eigen::Map<const Eigen::RowVectorXd>;
}

ChordCost::ChordCost(const base::ChannelMatrix& values, const std::vector<int>& columns)
    : frames_(static_cast<int>(values.rows())) {
  std::vector<int> varying;
  for (int column : columns) {
    if (column < 0 || column >= values.cols())
      throw std::invalid_argument("ChordCost: column " + std::to_string(column) + " out of range");
    // A constant column is reconstructed exactly by any chord: it adds 0 to every cost and every
    // distance, so it is left out (CMU clips have 20 such rotation channels of 93).
    if (frames_ > 0 && values.col(column).maxCoeff() != values.col(column).minCoeff())
      varying.push_back(column);
  }
  columns_ = static_cast<int>(varying.size());
  centred_.resize(frames_, columns_);
  for (int c = 0; c < columns_; ++c) centred_.col(c) = values.col(varying[c]);
  build();
}

namespace {
std::vector<int> every_column(const base::ChannelMatrix& values) {
  std::vector<int> columns(static_cast<size_t>(values.cols()));
  for (int c = 0; c < static_cast<int>(values.cols()); ++c) columns[c] = c;
  return columns;
}
}  // namespace

ChordCost::ChordCost(const base::ChannelMatrix& values) : ChordCost(values, every_column(values)) {}

void ChordCost::build() {
  if (frames_ > 0) centred_.rowwise() -= centred_.colwise().mean();
  // Row 0 is the empty sum; every other row is written below (no zeroing of the whole tables).
  for (base::ChannelMatrix* sums : {&sum_x_, &sum_tx_, &sum_xx_column_}) {
    sums->resize(frames_ + 1, columns_);
    sums->row(0).setZero();
  }
  sum_xx_.assign(static_cast<size_t>(frames_) + 1, 0.0);
  for (int t = 0; t < frames_; ++t) {
    sum_xx_column_.row(t + 1) = sum_xx_column_.row(t) + centred_.row(t).cwiseAbs2();
    sum_x_.row(t + 1) = sum_x_.row(t) + centred_.row(t);
    sum_tx_.row(t + 1) = sum_tx_.row(t) + static_cast<double>(t) * centred_.row(t);
    sum_xx_[t + 1] = sum_xx_[t] + centred_.row(t).squaredNorm();
  }
  own_sx_.resize(frames_);
  own_stx_.resize(frames_);
  own_xx_.resize(frames_);
  for (int t = 0; t < frames_; ++t) {
    own_sx_[t] = centred_.row(t).dot(sum_x_.row(t + 1));
    own_stx_[t] = centred_.row(t).dot(sum_tx_.row(t + 1));
    own_xx_[t] = centred_.row(t).squaredNorm();
  }
}

double ChordCost::segment(int i, int j) const {
  const int h = j - i;  // the chord spans h frames; h - 1 of them are reconstructed
  if (h <= 1) return 0.0;
  // Expressions only (no temporaries): this runs millions of times per optimum.
  const RowMap xi(row(i), columns_);
  const RowMap xj(row(j), columns_);
  const auto d = xj - xi;
  // Sums over the interior u in [i+1, j-1].
  const auto sx = sum_x_.row(j) - sum_x_.row(i + 1);
  const auto stx = sum_tx_.row(j) - sum_tx_.row(i + 1);  // sum of u * x[u]
  const double sxx = sum_xx_[j] - sum_xx_[i + 1];
  const double hd = static_cast<double>(h);
  // chord(u) = x_i + s_u d with s_u = (u - i) / h; sum s_u = (h-1)/2, sum s_u^2 = (h-1)(2h-1)/(6h).
  // sum |x_u - chord(u)|^2 = sxx - 2 sum x_u . chord(u) + sum |chord(u)|^2, where
  // sum x_u . chord(u) = x_i . sx + d . (sum (u - i) x_u) / h.
  const double cross = xi.dot(sx) + d.dot(stx - static_cast<double>(i) * sx) / hd;
  const double chord_sq = (hd - 1.0) * (xi.squaredNorm() + xi.dot(d)) +
                          (hd - 1.0) * (2.0 * hd - 1.0) / (6.0 * hd) * d.squaredNorm();
  return std::max(0.0, sxx - 2.0 * cross + chord_sq);
}

void ChordCost::segment_block(int first, int j0, int j1, Eigen::MatrixXd& out,
                              BlockWorkspace& workspace) const {
  const int m = j1 - 1 - first;  // starts first .. j1-2
  const int b = j1 - j0;         // ends j0 .. j1-1
  if (m <= 0 || b <= 0) return;
  // Buffers grow to the largest block seen and are reused: reallocating them per block costs
  // more than the products (page faults on every fresh allocation).
  auto reserve = [](auto& matrix, Eigen::Index rows, Eigen::Index cols) {
    if (matrix.rows() < rows || matrix.cols() != cols) matrix.resize(std::max(rows, 2 * matrix.rows()), cols);
  };
  reserve(out, m, b);
  reserve(workspace.ends, 2 * b, columns_);
  reserve(workspace.prefixes, m, columns_);
  reserve(workspace.start_end, m, 2 * b);
  reserve(workspace.prefix_end, m, b);
  // segment(i, j) needs five dot products per pair (x_i and the prefix rows SX[i+1], STX[i+1] of
  // each start against x_j, SX[j], STX[j] of each end), but they enter the cross term
  // sum x_u . chord(u) only as
  //   h cross = x_i . W_j + V_i . x_j + (terms of one frame alone),
  //   W_j = j SX[j] - STX[j] = sum over u < j of (j - u) x[u],
  //   V_i = i SX[i+1] - STX[i+1] = -(sum over u <= i of (u - i) x[u]),
  // so three products per pair are enough: x_i . W_j and x_i . x_j in one matrix product, V_i . x_j
  // in another (SX, STX: the prefix sums of x and t*x).
  auto ends = workspace.ends.topRows(2 * b);
  for (int col = 0; col < b; ++col) {
    const int j = j0 + col;
    ends.row(col) = static_cast<double>(j) * sum_x_.row(j) - sum_tx_.row(j);
  }
  ends.bottomRows(b) = centred_.middleRows(j0, b);
  auto start_end = workspace.start_end.topLeftCorner(m, 2 * b);
  // The products in Eigen's order for `x * ends.transpose()`, on the widest vectors the machine
  // has (row_products.hpp): the same doubles everywhere.
  const auto products = [&](const double* lhs, long lhs_stride, int lhs_rows, const double* rhs, long rhs_stride,
                            int rhs_rows, auto& product) {
    detail::row_products({.a = lhs, .a_stride = lhs_stride, .rows_a = lhs_rows, .b = rhs, .b_stride = rhs_stride,
                          .rows_b = rhs_rows, .depth = columns_, .out = product.data(),
                          .out_stride = product.outerStride()},
                         workspace.packed);
  };
  products(row(first), columns_, m, ends.data(), ends.outerStride(), 2 * b, start_end);
  auto prefixes = workspace.prefixes.topRows(m);
  for (int r = 0; r < m; ++r) {
    const int i = first + r;
    prefixes.row(r) = static_cast<double>(i) * sum_x_.row(i + 1) - sum_tx_.row(i + 1);
  }
  auto prefix_end = workspace.prefix_end.topLeftCorner(m, b);
  products(prefixes.data(), prefixes.outerStride(), m, row(j0), columns_, b, prefix_end);
  // The chord's weight of |x_j - x_i|^2 for a segment of h frames, (h - 1)(2h - 1) / 6h, by h:
  // the same operations as in the formula, once per length instead of once per pair.
  auto& chord_weight = workspace.chord_weight;
  const int longest = j1 - 1 - first;
  if (static_cast<int>(chord_weight.size()) <= longest) {
    const int from = static_cast<int>(chord_weight.size());
    chord_weight.resize(static_cast<std::size_t>(longest) + 1);
    for (int h = from; h <= longest; ++h) {
      const double hd = static_cast<double>(h);
      chord_weight[static_cast<std::size_t>(h)] = (hd - 1.0) * (2.0 * hd - 1.0) / (6.0 * hd);
    }
  }
  for (int col = 0; col < b; ++col) {
    const int j = j0 + col;
    const double e_j = own_sx_[j] - own_xx_[j];                            // x_j . SX[j]
    const double c_j = own_stx_[j] - static_cast<double>(j) * own_xx_[j];  // x_j . STX[j]
    const double n_j = own_xx_[j];
    const double jd = static_cast<double>(j);
    const int rows = std::min(m, j - 1 - first);  // starts past j - 2 give 0 (and past j, nothing)
    const double* se = &start_end(0, col);
    const double* se_same = &start_end(0, b + col);
    const double* pe = &prefix_end(0, col);
    double* result = &out(0, col);
    // One pair (start first + r, end j): every operation in the order of the formula, so that two
    // at a time (SSE2 lanes, element by element) give the same doubles as one at a time.
    const auto one = [&](int r) {
      const int i = first + r;
      const int h = j - i;
      const double hd = static_cast<double>(h);
      const double xi_xj = se_same[r];
      // h cross = x_i.W_j + V_i.x_j + x_j.STX[j] - i x_j.SX[j] + x_i.STX[i+1] - j x_i.SX[i+1]
      const double cross = (se[r] + pe[r] + c_j - static_cast<double>(i) * e_j + own_stx_[i] - jd * own_sx_[i]) / hd;
      const double d_sq = n_j - 2.0 * xi_xj + own_xx_[i];
      const double sxx = sum_xx_[static_cast<std::size_t>(j)] - sum_xx_[static_cast<std::size_t>(i) + 1];
      const double value = sxx - 2.0 * cross + (hd - 1.0) * xi_xj + chord_weight[static_cast<std::size_t>(h)] * d_sq;
      result[r] = std::max(0.0, value);
    };
    int r = 0;
#if defined(__SSE2__)
    const __m128d two = _mm_set1_pd(2.0), unit = _mm_set1_pd(1.0), zero = _mm_setzero_pd();
    const __m128d e2 = _mm_set1_pd(e_j), c2 = _mm_set1_pd(c_j), n2 = _mm_set1_pd(n_j), j2 = _mm_set1_pd(jd);
    const __m128d sxx_j = _mm_set1_pd(sum_xx_[static_cast<std::size_t>(j)]);
    for (; r + 2 <= rows; r += 2) {
      const int i = first + r;
      const __m128d id = _mm_setr_pd(static_cast<double>(i), static_cast<double>(i + 1));
      const __m128d hd = _mm_sub_pd(j2, id);  // j - i, exact in doubles
      const __m128d xi_xj = _mm_loadu_pd(se_same + r);
      __m128d cross = _mm_add_pd(_mm_add_pd(_mm_loadu_pd(se + r), _mm_loadu_pd(pe + r)), c2);
      cross = _mm_sub_pd(cross, _mm_mul_pd(id, e2));
      cross = _mm_add_pd(cross, _mm_loadu_pd(own_stx_.data() + i));
      cross = _mm_sub_pd(cross, _mm_mul_pd(j2, _mm_loadu_pd(own_sx_.data() + i)));
      cross = _mm_div_pd(cross, hd);
      const __m128d d_sq = _mm_add_pd(_mm_sub_pd(n2, _mm_mul_pd(two, xi_xj)), _mm_loadu_pd(own_xx_.data() + i));
      const __m128d sxx = _mm_sub_pd(sxx_j, _mm_loadu_pd(sum_xx_.data() + i + 1));
      const __m128d weight = _mm_setr_pd(chord_weight[static_cast<std::size_t>(j - i)], chord_weight[static_cast<std::size_t>(j - i - 1)]);
      __m128d value = _mm_sub_pd(sxx, _mm_mul_pd(two, cross));
      value = _mm_add_pd(value, _mm_mul_pd(_mm_sub_pd(hd, unit), xi_xj));
      value = _mm_add_pd(value, _mm_mul_pd(weight, d_sq));
      _mm_storeu_pd(result + r, _mm_max_pd(value, zero));  // max(0, value): 0 for NaN and -0 too
    }
#endif
    for (; r < rows; ++r) one(r);
  }
}

double ChordCost::interior_line_fit(int i, int j) const {
  const int first = i + 1;
  const int n = j - i - 1;  // interior frames
  if (n <= 2) return 0.0;
  const double nd = static_cast<double>(n);
  const auto sx = sum_x_.row(j) - sum_x_.row(first);
  // Time measured from the first interior frame: sum tau x, sum tau = n(n-1)/2,
  // sum (tau - mean)^2 = n(n^2-1)/12.
  const double mean_tau = (nd - 1.0) / 2.0;
  const double var_tau = nd * (nd * nd - 1.0) / 12.0;
  const auto cov = sum_tx_.row(j) - sum_tx_.row(first) - (static_cast<double>(first) + mean_tau) * sx;
  const double sxx = sum_xx_[j] - sum_xx_[first];
  return std::max(0.0, sxx - sx.squaredNorm() / nd - cov.squaredNorm() / var_tau);
}

double ChordCost::end_anchored_line_fit(int i, int j) const {
  const int first = i + 1;
  const int n = j - i - 1;  // interior frames u = first .. j-1
  if (n <= 1) return 0.0;
  const double nd = static_cast<double>(n);
  // y_u = x_u - x_j, w_u = u - j (-n .. -1): residual sum |y|^2 - |sum w y|^2 / sum w^2.
  const RowMap xj(row(j), columns_);
  const auto sx = sum_x_.row(j) - sum_x_.row(first);
  const auto stx = sum_tx_.row(j) - sum_tx_.row(first);
  const double sum_w = -nd * (nd + 1.0) / 2.0;
  const double sum_ww = nd * (nd + 1.0) * (2.0 * nd + 1.0) / 6.0;
  const auto wy = stx - static_cast<double>(j) * sx - sum_w * xj;
  const double yy = (sum_xx_[j] - sum_xx_[first]) - 2.0 * xj.dot(sx) + nd * xj.squaredNorm();
  return std::max(0.0, yy - wy.squaredNorm() / sum_ww);
}

double ChordCost::largest_column_line_fit(int first, int last) const {
  const int n = last - first + 1;
  if (n <= 2 || columns_ == 0) return 0.0;
  const double nd = static_cast<double>(n);
  const double mean_tau = (nd - 1.0) / 2.0;
  const double var_tau = nd * (nd * nd - 1.0) / 12.0;
  const auto sx = sum_x_.row(last + 1) - sum_x_.row(first);
  const auto cov = sum_tx_.row(last + 1) - sum_tx_.row(first) - (static_cast<double>(first) + mean_tau) * sx;
  const auto sxx = sum_xx_column_.row(last + 1) - sum_xx_column_.row(first);
  return std::max(0.0, (sxx - sx.cwiseAbs2() / nd - cov.cwiseAbs2() / var_tau).maxCoeff());
}

double ChordCost::key_set(const base::KeySet& keys) const {
  double total = 0.0;
  for (size_t k = 1; k < keys.size(); ++k) total += segment(keys[k - 1], keys[k]);
  return total;
}

double ChordCost::key_set_direct(const base::KeySet& keys) const {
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
