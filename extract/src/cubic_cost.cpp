#include "keyscope/extract/cubic_cost.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <type_traits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "cubic_block.hpp"
#include "keyscope/extract/cubic.hpp"
#include "row_products.hpp"

namespace keyscope::extract {

namespace detail {
bool has_cubic_block_avx512() {
#if defined(KEYSCOPE_ROW_PRODUCTS_X86)
  return has_row_product_kernel(RowProductKernel::Avx512);
#else
  return false;
#endif
}
}  // namespace detail

namespace {

using RowMap = Eigen::Map<const Eigen::ArrayXd>;

std::vector<int> varying_columns(const base::ChannelMatrix& values) {
  std::vector<int> varying;
  for (int c = 0; c < static_cast<int>(values.cols()); ++c)
    if (values.rows() > 0 && values.col(c).maxCoeff() != values.col(c).minCoeff()) varying.push_back(c);
  return varying;
}

base::ChannelMatrix varying_part(const base::ChannelMatrix& values) {
  const std::vector<int> varying = varying_columns(values);
  base::ChannelMatrix out(values.rows(), static_cast<Eigen::Index>(varying.size()));
  for (std::size_t c = 0; c < varying.size(); ++c) out.col(static_cast<Eigen::Index>(c)) = values.col(varying[c]);
  if (out.rows() > 0) out.rowwise() -= out.colwise().mean();
  return out;
}

// A row of values, as an array.
using ConstSums = Eigen::Map<const Eigen::ArrayXd>;

// Sums of the powers 0..6 of the values added so far, in long double: the Gram matrices of the
// fits over n frames need sum over w < n of w^k.
struct PowerSums {
  std::array<long double, 7> sums{};
  void add(long double value) {
    long double power = 1.0L;
    for (long double& sum : sums) {
      sum += power;
      power *= value;
    }
  }
  long double operator[](std::size_t k) const { return sums[k]; }
};

// The inverse of the Cholesky factor of a small Gram matrix g = L L' (lower triangular, row by
// row), in long double, its lower triangle packed row-major into doubles.
template <int N, std::size_t Packed>
std::array<double, Packed> inverse_cholesky_factor(const long double (&g)[N][N]) {
  static_assert(Packed == N * (N + 1) / 2);
  long double l[N][N] = {};
  for (int a = 0; a < N; ++a)
    for (int b = 0; b <= a; ++b) {
      long double sum = g[a][b];
      for (int k = 0; k < b; ++k) sum -= l[a][k] * l[b][k];
      l[a][b] = a == b ? std::sqrt(sum) : sum / l[b][b];
    }
  long double inv[N][N] = {};
  for (int a = 0; a < N; ++a) {
    inv[a][a] = 1.0L / l[a][a];
    for (int b = 0; b < a; ++b) {
      long double sum = 0.0L;
      for (int k = b; k < a; ++k) sum += l[a][k] * inv[k][b];
      inv[a][b] = -sum / l[a][a];
    }
  }
  std::array<double, Packed> out{};
  std::size_t e = 0;
  for (int a = 0; a < N; ++a)
    for (int b = 0; b <= a; ++b) out[e++] = static_cast<double>(inv[a][b]);
  return out;
}

}  // namespace

base::ChannelMatrix cubic_cost_values(const base::MotionData& motion, const CubicWeights& weights,
                                      base::WorkerPool* workers) {
  const auto weight = [](const std::vector<double>& list, std::size_t joint) {
    return joint < list.size() ? std::sqrt(std::max(0.0, list[joint])) : 1.0;
  };
  const std::vector<Eigen::Matrix<double, Eigen::Dynamic, 4>> quaternions = continuous_quaternions(motion, workers);
  int columns = 0;
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    if (quaternions[j].rows() > 0) columns += 4;
    for (int column : motion.joints[j].position_column) columns += column >= 0 ? 1 : 0;
  }
  base::ChannelMatrix values(motion.frame_count(), columns);
  int next = 0;
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    if (quaternions[j].rows() == 0) continue;
    values.middleCols(next, 4) = weight(weights.rotation, j) * quaternions[j];
    next += 4;
  }
  for (std::size_t j = 0; j < motion.joints.size(); ++j)
    for (int column : motion.joints[j].position_column)
      if (column >= 0) values.col(next++) = weight(weights.translation, j) * motion.channels.col(column);
  return values;
}

CubicWeights subtree_weights(const base::MotionData& motion, const base::ChannelMatrix& positions,
                             const std::vector<int>& point_parents, const std::vector<int>& point_joint) {
  CubicWeights weights;
  weights.rotation.assign(motion.joints.size(), 0.0);
  weights.translation.assign(motion.joints.size(), 0.0);
  const int points = static_cast<int>(point_parents.size());
  const int frames = static_cast<int>(positions.rows());
  if (positions.cols() < 3L * points) return weights;
  for (int q = 0; q < points; ++q) {
    if (point_joint[static_cast<std::size_t>(q)] >= 0)
      weights.translation[static_cast<std::size_t>(point_joint[static_cast<std::size_t>(q)])] += 1.0;
    for (int a = point_parents[static_cast<std::size_t>(q)]; a >= 0; a = point_parents[static_cast<std::size_t>(a)]) {
      const int joint = point_joint[static_cast<std::size_t>(a)];
      if (joint < 0) continue;
      weights.translation[static_cast<std::size_t>(joint)] += 1.0;
      double squared = 0.0;
      for (int f = 0; f < frames; ++f)
        squared += (positions.row(f).segment<3>(3 * q) - positions.row(f).segment<3>(3 * a)).squaredNorm();
      weights.rotation[static_cast<std::size_t>(joint)] += 4.0 * squared / std::max(1, frames);
    }
  }
  return weights;
}

CubicCost::CubicCost(const base::ChannelMatrix& values)
    : frames_(static_cast<int>(values.rows())), centred_(varying_part(values)) {
  columns_ = static_cast<int>(centred_.cols());
  // Per length L >= 3 the sums over the interior k = 1..L-1 of s^m, s = k / L (m = 0..6), in
  // long double: the tangent terms' normal matrix combines them with alternating signs.
  terms_.assign(static_cast<std::size_t>(std::max(frames_, 0)) + 1, LengthTerms{});
  PowerSums power_sums;  // sum over k = 1 .. L-1 of k^m
  for (int length = 2; length <= frames_; ++length) {
    power_sums.add(length - 1);
    if (length < 3) continue;
    const long double l = length;
    std::array<long double, 7> p{};
    long double scale = 1.0L;
    for (std::size_t m = 0; m < p.size(); ++m) {
      p[m] = power_sums[m] / scale;
      scale *= l;
    }
    const long double uu = l * l * (p[2] - 4 * p[3] + 6 * p[4] - 4 * p[5] + p[6]);
    const long double uv = -l * l * (p[3] - 3 * p[4] + 3 * p[5] - p[6]);
    const long double vv = l * l * (p[4] - 2 * p[5] + p[6]);
    const long double det = uu * vv - uv * uv;
    LengthTerms& t = terms_[static_cast<std::size_t>(length)];
    t.inv_uu = static_cast<double>(vv / det);
    t.inv_uv = static_cast<double>(-uv / det);
    t.inv_vv = static_cast<double>(uu / det);
    t.u_z2 = static_cast<double>(-2.0L / l);
    t.u_z3 = static_cast<double>(1.0L / (l * l));
    t.u_d = static_cast<double>(-l * (p[2] - 2 * p[3] + p[4]));
    t.v_z2 = static_cast<double>(-1.0L / l);
    t.v_z3 = static_cast<double>(1.0L / (l * l));
    t.v_d = static_cast<double>(l * (p[3] - p[4]));
    t.r_z1 = static_cast<double>(-2.0L / l);
    t.r_d = static_cast<double>(p[2]);
    // The projection inv_uu bu.bu + 2 inv_uv bu.bv + inv_vv bv.bv with bu = U . (Z1, Z2, Z3, d)
    // and bv = V . (Z1, Z2, Z3, d) is sum over a, b of Q_ab (w_a . w_b), Q = inv_uu U U' +
    // inv_uv (U V' + V U') + inv_vv V V'; the chord adds r_z1 Z1.d + r_d d.d.
    const long double iuu = vv / det, iuv = -uv / det, ivv = uu / det;
    const long double u[4] = {1.0L, -2.0L / l, 1.0L / (l * l), -l * (p[2] - 2 * p[3] + p[4])};
    const long double v[4] = {0.0L, -1.0L / l, 1.0L / (l * l), l * (p[3] - p[4])};
    const auto q = [&](int a, int b) { return iuu * u[a] * u[b] + iuv * (u[a] * v[b] + v[a] * u[b]) + ivv * v[a] * v[b]; };
    t.gram = {static_cast<double>(-q(0, 0)),         static_cast<double>(-2 * q(0, 1)),
              static_cast<double>(-2 * q(0, 2)),     static_cast<double>(-q(1, 1)),
              static_cast<double>(-2 * q(1, 2)),     static_cast<double>(-q(2, 2)),
              static_cast<double>(-2.0L / l - 2 * q(0, 3)), static_cast<double>(-2 * q(1, 3)),
              static_cast<double>(-2 * q(2, 3)),     static_cast<double>(p[2] - q(3, 3))};
  }
  build_levels();
  build_whitening();
  build_chunks();
  build_anchored_terms();
}

void CubicCost::build_whitening() {
  long double total = 0.0L;
  for (int t = 0; t < frames_; ++t) total += static_cast<long double>(RowMap(row(t), columns_).square().sum());
  // The chunk moments are within a few units of 2^-53 of their magnitudes (the whole chunks of a
  // long interior, about frame 0, lose at most (N / kChunk)^3 of that); what cancels in a
  // segment's residual is at most of the clip's total square: 1e-12 of it is far above that.
  bound_margin_ = 1e-12 * static_cast<double>(total);
  whiten_.assign(static_cast<std::size_t>(frames_) + 1, std::array<double, 10>{});
  PowerSums power_sums;  // sum over w = 0 .. n-1 of w^k
  for (int n = 1; n <= frames_; ++n) {
    power_sums.add(n - 1);
    if (n < 5) continue;  // four frames or fewer: a cubic through each, residual 0
    // n^k by products (powl was a tenth of a short clip's set-up).
    std::array<long double, 7> n_power{};
    n_power[0] = 1.0L;
    for (std::size_t k = 1; k < n_power.size(); ++k) n_power[k] = n_power[k - 1] * n;
    long double g[4][4];
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) g[a][b] = power_sums[static_cast<std::size_t>(a + b)] / n_power[static_cast<std::size_t>(a + b)];
    whiten_[static_cast<std::size_t>(n)] = inverse_cholesky_factor<4, 10>(g);
  }
}

void CubicCost::build_anchored_terms() {
  // Per interior length n: sum over w < n of (w / n)^r (r = 0..3), and the inverse Cholesky
  // factor of the Gram matrix of (t, t^2, t^3), t = w / n - 1, over w = 0 .. n-1.
  power_sums_.assign(static_cast<std::size_t>(frames_) + 1, std::array<double, 4>{});
  anchored_whiten_.assign(static_cast<std::size_t>(frames_) + 1, std::array<double, 6>{});
  PowerSums raw;  // sum over w = 0 .. n-1 of w^k
  for (int n = 1; n <= frames_; ++n) {
    raw.add(n - 1);
    const long double ln = n;
    // sum (w / n)^k, then the moments of t = w / n - 1: sum t^k = sum_r C(k, r) (-1)^(k-r) p_r.
    std::array<long double, 7> p{};
    long double ln_power = 1.0L;
    for (std::size_t k = 0; k < p.size(); ++k) {
      p[k] = raw[k] / ln_power;
      ln_power *= ln;
    }
    for (int r = 0; r < 4; ++r) power_sums_[static_cast<std::size_t>(n)][static_cast<std::size_t>(r)] = static_cast<double>(p[static_cast<std::size_t>(r)]);
    if (n < 4) continue;
    std::array<long double, 7> t{};
    for (int k = 0; k < 7; ++k) {
      long double binomial = 1.0L, sum = 0.0L;
      for (int r = k; r >= 0; --r) {  // C(k, r) (-1)^(k - r) p_r
        sum += ((k - r) % 2 == 0 ? 1.0L : -1.0L) * binomial * p[static_cast<std::size_t>(r)];
        binomial = binomial * r / (k - r + 1);
      }
      t[static_cast<std::size_t>(k)] = sum;
    }
    long double g[3][3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) g[a][b] = t[static_cast<std::size_t>(a + b + 2)];
    anchored_whiten_[static_cast<std::size_t>(n)] = inverse_cholesky_factor<3, 6>(g);
  }
  // The anchored residual adds |x[j]|^2 n and 2 x[j] . sum x to the interior's square: its
  // rounding is within a few units of 2^-52 of the largest square any n frames and x[j] make,
  // which 1e-12 of n + 1 times the largest frame's square (over the clip) bounds.
  double largest = 0.0;
  for (int f = 0; f < frames_; ++f) largest = std::max(largest, RowMap(row(f), columns_).square().sum());
  anchored_margin_ = bound_margin_ + 1e-12 * (frames_ + 1.0) * largest;
}

void CubicCost::build_chunks() {
  // Moments about each chunk's first frame o: local(g, w) = sum over u in [o, o + w) of
  // (u - o)^m x[u]; cumulative(g) = sum over the chunks before g of u^m x[u] (about frame 0, for
  // the whole chunks of a long interior); squares(t) = sum over u < t of x[u]^2.
  const int chunks = frames_ / kChunk + 1;
  // Every row is written below but each chunk's first (0, before any frame) and the rows past the
  // last frame: only those are zeroed (zeroing the whole tables first was a tenth of a clip's set-up).
  const Eigen::Index rows = static_cast<Eigen::Index>(chunks) * (kChunk + 1);
  const Eigen::Index last_written = static_cast<Eigen::Index>(frames_ / kChunk) * (kChunk + 1) + frames_ % kChunk;
  for (auto& local : chunk_local_) {
    local.resize(rows, columns_);
    for (int g = 0; g < chunks; ++g) local.row(static_cast<Eigen::Index>(g) * (kChunk + 1)).setZero();
    local.bottomRows(rows - last_written - 1).setZero();
  }
  for (auto& cumulative : chunk_cumulative_) cumulative.setZero(chunks + 1, columns_);
  squares_.resize(frames_ + 1, columns_);
  squares_.row(0).setZero();
  for (int t = 0; t < frames_; ++t) {
    const int g = t / kChunk, w = t % kChunk;
    const Eigen::Index at = static_cast<Eigen::Index>(g) * (kChunk + 1) + w;
    const auto x = centred_.row(t).array();
    double local_power = 1.0;
    for (int m = 0; m < 4; ++m) {
      chunk_local_[m].row(at + 1) = chunk_local_[m].row(at).array() + local_power * x;
      local_power *= w;
    }
    squares_.row(t + 1) = squares_.row(t).array() + x.square();
  }
  for (int g = 0; g < chunks; ++g) {
    const int size = std::min(kChunk, frames_ - g * kChunk);
    const double o = static_cast<double>(g) * kChunk;
    const Eigen::Index end = static_cast<Eigen::Index>(g) * (kChunk + 1) + std::max(size, 0);
    // The chunk's total about frame 0: sum (w + o)^m x = sum_r C(m, r) o^(m-r) local_r.
    const auto l0 = chunk_local_[0].row(end).array(), l1 = chunk_local_[1].row(end).array();
    const auto l2 = chunk_local_[2].row(end).array(), l3 = chunk_local_[3].row(end).array();
    chunk_cumulative_[0].row(g + 1) = chunk_cumulative_[0].row(g).array() + l0;
    chunk_cumulative_[1].row(g + 1) = chunk_cumulative_[1].row(g).array() + l1 + o * l0;
    chunk_cumulative_[2].row(g + 1) = chunk_cumulative_[2].row(g).array() + l2 + 2 * o * l1 + o * o * l0;
    chunk_cumulative_[3].row(g + 1) =
        chunk_cumulative_[3].row(g).array() + l3 + 3 * o * l2 + 3 * o * o * l1 + o * o * o * l0;
  }
}

void CubicCost::interior_moments(int i, int j, InteriorMoments& out, bool chunk_by_chunk) const {
  const int first = i + 1;
  // The interior's moments about its first frame, from at most three parts: the rest of the
  // first chunk, the whole chunks between (about frame 0: only for interiors longer than a
  // chunk, so the shift loses at most (N / kChunk)^3 of the 53 bits), the start of the last.
  Eigen::ArrayXd& m0 = out.m[0];
  Eigen::ArrayXd& m1 = out.m[1];
  Eigen::ArrayXd& m2 = out.m[2];
  Eigen::ArrayXd& m3 = out.m[3];
  m0.setZero(columns_);
  m1.setZero(columns_);
  m2.setZero(columns_);
  m3.setZero(columns_);
  // A part's moments a_r (r = 0..3) about `origin`, as rows high[r] - low[r] (high[r] alone where
  // low is null), added shifted to the interior's first frame:
  // sum (u - first)^m x = sum_r C(m, r) delta^(m-r) a_r. On AVX-512 the same operations eight
  // columns at a time (cubic_block.hpp).
  const bool wide = detail::has_cubic_block_avx512();
  double* const sums[4] = {m0.data(), m1.data(), m2.data(), m3.data()};
  const auto add = [&](const auto& a0, const auto& a1, const auto& a2, const auto& a3, double delta) {
    m0 += a0;
    m1 += a1 + delta * a0;
    m2 += a2 + 2 * delta * a1 + delta * delta * a0;
    m3 += a3 + 3 * delta * a2 + 3 * delta * delta * a1 + delta * delta * delta * a0;
  };
  using Rows = std::array<const double*, 4>;  // one row of each of the four moments
  const auto part = [&](const Rows& high, const Rows* low, double origin) {
    const double delta = origin - first;
    if (wide) {
      detail::add_moments_avx512(sums, high.data(), low != nullptr ? low->data() : nullptr, delta, columns_);
      return;
    }
    const auto at = [&](const double* row_data) { return RowMap(row_data, columns_); };
    if (low == nullptr) {
      add(at(high[0]), at(high[1]), at(high[2]), at(high[3]), delta);
    } else {
      const Rows& l = *low;
      add(at(high[0]) - at(l[0]), at(high[1]) - at(l[1]), at(high[2]) - at(l[2]), at(high[3]) - at(l[3]), delta);
    }
  };
  // Row w of chunk g's local moments (about its first frame), and row r of the cumulative ones.
  const auto local = [&](int g, int w) {
    const Eigen::Index r = static_cast<Eigen::Index>(g) * (kChunk + 1) + w;
    return Rows{chunk_local_[0].row(r).data(), chunk_local_[1].row(r).data(), chunk_local_[2].row(r).data(),
                chunk_local_[3].row(r).data()};
  };
  const auto cumulative = [&](int r) {
    return Rows{chunk_cumulative_[0].row(r).data(), chunk_cumulative_[1].row(r).data(),
                chunk_cumulative_[2].row(r).data(), chunk_cumulative_[3].row(r).data()};
  };
  const int g1 = first / kChunk, g2 = (j - 1) / kChunk;
  const int w1 = first - g1 * kChunk;
  const auto start_of_first = local(g1, w1);
  if (g1 == g2) {
    part(local(g1, j - g1 * kChunk), &start_of_first, static_cast<double>(g1) * kChunk);
  } else {
    part(local(g1, kChunk), &start_of_first, static_cast<double>(g1) * kChunk);
    if (g2 > g1 + 1 && chunk_by_chunk) {
      // Each whole chunk about its own first frame, shifted to the interior's: no cancellation
      // beyond that of the direct sum.
      for (int g = g1 + 1; g < g2; ++g) part(local(g, kChunk), nullptr, static_cast<double>(g) * kChunk);
    } else if (g2 > g1 + 1) {
      const auto before = cumulative(g1 + 1);
      part(cumulative(g2), &before, 0.0);
    }
    part(local(g2, j - g2 * kChunk), nullptr, static_cast<double>(g2) * kChunk);
  }
  out.squares = squares_.row(j).array() - squares_.row(first).array();
}

double CubicCost::free_fit(const InteriorMoments& moments, int n) const {
  const Eigen::ArrayXd& m0 = moments.m[0];
  const Eigen::ArrayXd& m1 = moments.m[1];
  const Eigen::ArrayXd& m2 = moments.m[2];
  const Eigen::ArrayXd& m3 = moments.m[3];
  const std::array<double, 10>& wh = whiten_[static_cast<std::size_t>(n)];
  const double s1 = 1.0 / n, s2 = s1 * s1, s3 = s2 * s1;
  const auto y1 = wh[1] * m0 + (wh[2] * s1) * m1;
  const auto y2 = wh[3] * m0 + (wh[4] * s1) * m1 + (wh[5] * s2) * m2;
  const auto y3 = wh[6] * m0 + (wh[7] * s1) * m1 + (wh[8] * s2) * m2 + (wh[9] * s3) * m3;
  const double q = moments.squares.sum();
  const double projection = wh[0] * wh[0] * m0.square().sum() + y1.square().sum() + y2.square().sum() + y3.square().sum();
  return std::max(0.0, q - projection - bound_margin_);
}

double CubicCost::segment_lower_bound(int i, int j) const {
  const int n = j - (i + 1);  // interior frames [i + 1, j)
  if (n < 5 || columns_ == 0) return 0.0;
  thread_local InteriorMoments moments;
  interior_moments(i, j, moments);
  return free_fit(moments, n);
}

double CubicCost::end_anchored_lower_bound(int i, int j) const {
  // The least-squares fit of the interior by cubics through x[j]: the fitted Hermite is one, and
  // a start further back only adds frames to fit under the same constraint, so the bound never
  // decreases as i moves back. With y = x - x[j] and t = w / n - 1 (w = u - first, so t = 0 at
  // j), the fit is over the basis (t, t^2, t^3): residual = |y|^2 - |W mu|^2, mu_a = sum t^a y,
  // W the inverse Cholesky factor of their Gram matrix (anchored_whiten_[n]).
  const int n = j - (i + 1);
  if (n < 5 || columns_ == 0) return 0.0;  // four frames or fewer: a cubic through x[j] fits them
  thread_local InteriorMoments moments;
  thread_local Eigen::ArrayXd nu0, nu1, nu2, nu3;
  interior_moments(i, j, moments);
  const std::array<double, 4>& sums = power_sums_[static_cast<std::size_t>(n)];  // sum w^r / n^r
  const ConstSums xj(row(j), columns_);
  const double s1 = 1.0 / n, s2 = s1 * s1, s3 = s2 * s1;
  // Normalised moments of y about the first frame: nu_r = sum (w / n)^r (x - x[j]).
  nu0 = moments.m[0] - sums[0] * xj;
  nu1 = s1 * moments.m[1] - sums[1] * xj;
  nu2 = s2 * moments.m[2] - sums[2] * xj;
  nu3 = s3 * moments.m[3] - sums[3] * xj;
  const auto mu1 = nu1 - nu0;
  const auto mu2 = nu2 - 2.0 * nu1 + nu0;
  const auto mu3 = nu3 - 3.0 * nu2 + 3.0 * nu1 - nu0;
  const std::array<double, 6>& wh = anchored_whiten_[static_cast<std::size_t>(n)];
  const double squares = moments.squares.sum() - 2.0 * (xj * moments.m[0]).sum() + n * xj.square().sum();
  const double projection = (wh[0] * mu1).square().sum() + (wh[1] * mu1 + wh[2] * mu2).square().sum() +
                            (wh[3] * mu1 + wh[4] * mu2 + wh[5] * mu3).square().sum();
  // At least the free fit (segment_lower_bound) but for rounding, which the margins cover.
  return std::max(0.0, squares - projection - anchored_margin_);
}

namespace {

// One start's running state over its interior frames k = 1, 2, ..., in one row of
// 3 D + 7 values: the sums Z_m = sum k^m (x[i+k] - x[i]) (m = 1..3, D values each), then
// |z|^2 summed over the columns and the six products Z_m . Z_n (m <= n) over the columns. The
// residual at an end j (L = j - i, d = x[j] - x[i]) is a fixed combination, per L, of |z|^2,
// those six, Z_m . d and d . d (LengthTerms::gram), so evaluating an end takes four products
// over the columns, and adding frame j to the interior (k = L, step d) updates the six from the
// same four: Z_m . Z_n grows by L^n Z_m . d + L^m Z_n . d + L^(m+n) d . d.
constexpr int kStateScalars = 7;
enum : int { kZZ = 0, kS11, kS12, kS13, kS22, kS23, kS33 };

#if defined(__SSE2__)
using Packet = __m128d;
inline Packet load(const double* p) { return _mm_loadu_pd(p); }
inline void store(double* p, Packet v) { _mm_storeu_pd(p, v); }
inline Packet splat(double v) { return _mm_set1_pd(v); }
inline Packet zero() { return _mm_setzero_pd(); }
// +, - and * are the compiler's own on __m128d: addpd, subpd, mulpd.
inline double lane_sum(Packet v) { return _mm_cvtsd_f64(_mm_add_sd(v, _mm_unpackhi_pd(v, v))); }
#else
struct Packet {
  double lo, hi;
};
inline Packet load(const double* p) { return {p[0], p[1]}; }
inline void store(double* p, Packet v) { p[0] = v.lo, p[1] = v.hi; }
inline Packet splat(double v) { return {v, v}; }
inline Packet zero() { return {0.0, 0.0}; }
inline Packet operator+(Packet a, Packet b) { return {a.lo + b.lo, a.hi + b.hi}; }
inline Packet operator-(Packet a, Packet b) { return {a.lo - b.lo, a.hi - b.hi}; }
inline Packet operator*(Packet a, Packet b) { return {a.lo * b.lo, a.hi * b.hi}; }
inline double lane_sum(Packet v) { return v.lo + v.hi; }
#endif

// Z_1 . d, Z_2 . d, Z_3 . d and d . d over the columns.
struct StepProducts {
  double z1d = 0, z2d = 0, z3d = 0, dd = 0;
};

// The state's seven scalars after the step of frame k (its products p) joins the sums.
void add_to_scalars(double* s, const StepProducts& p, int k) {
  const double kd = k;
  const double k2 = kd * kd, k3 = k2 * kd, k4 = k2 * k2, k5 = k4 * kd, k6 = k3 * k3;
  s[kZZ] += p.dd;
  s[kS11] += 2.0 * kd * p.z1d + k2 * p.dd;
  s[kS12] += k2 * p.z1d + kd * p.z2d + k3 * p.dd;
  s[kS13] += k3 * p.z1d + kd * p.z3d + k4 * p.dd;
  s[kS22] += 2.0 * k2 * p.z2d + k4 * p.dd;
  s[kS23] += k3 * p.z2d + k2 * p.z3d + k5 * p.dd;
  s[kS33] += 2.0 * k3 * p.z3d + k6 * p.dd;
}

// One step's four products, accumulated packet by packet in column order (one accumulator per
// product), then the odd column.
struct Accumulators {
  Packet z1d = zero(), z2d = zero(), z3d = zero(), dd = zero();
  StepProducts total() const { return {lane_sum(z1d), lane_sum(z2d), lane_sum(z3d), lane_sum(dd)}; }
};

// One packet of a step d on the sums (a1, a2, a3) held in registers: the four products, then,
// with `extend`, the step joined (a_m += k^m d, p_m = k^m).
inline void step_in_registers(Packet d, Packet& a1, Packet& a2, Packet& a3, Packet p1, Packet p2, Packet p3,
                              bool extend, Accumulators& acc) {
  acc.z1d = acc.z1d + a1 * d;
  acc.z2d = acc.z2d + a2 * d;
  acc.z3d = acc.z3d + a3 * d;
  acc.dd = acc.dd + d * d;
  if (extend) {
    a1 = a1 + p1 * d;
    a2 = a2 + p2 * d;
    a3 = a3 + p3 * d;
  }
}

// The step d = x[k] - x[i] (row xk) on the sums z = (Z1 | Z2 | Z3) at columns c, c + 1.
inline void step_packet(const double* xi, const double* xk, double* z1, double* z2, double* z3, int c, Packet p1,
                        Packet p2, Packet p3, bool extend, Accumulators& acc) {
  Packet a1 = load(z1 + c), a2 = load(z2 + c), a3 = load(z3 + c);
  step_in_registers(load(xk + c) - load(xi + c), a1, a2, a3, p1, p2, p3, extend, acc);
  if (extend) {
    store(z1 + c, a1);
    store(z2 + c, a2);
    store(z3 + c, a3);
  }
}
inline void step_value(const double* xi, const double* xk, double* z1, double* z2, double* z3, int c, double k1,
                       double k2, double k3, bool extend, StepProducts& out) {
  const double d = xk[c] - xi[c];
  out.z1d += z1[c] * d;
  out.z2d += z2[c] * d;
  out.z3d += z3[c] * d;
  out.dd += d * d;
  if (extend) {
    z1[c] += k1 * d;
    z2[c] += k2 * d;
    z3[c] += k3 * d;
  }
}

// The four products of the step of frame k (row xk) with the current sums in one pass over the
// columns; with `extend`, the step also joins the sums and the state's scalars. segment() and
// segment_block() both take their steps through here or through two_steps, which gives the same
// values as two calls, so they agree bit for bit.
StepProducts step(const double* xi, const double* xk, double* state, int columns, int k, bool extend) {
  double* z1 = state;
  double* z2 = state + columns;
  double* z3 = state + 2 * columns;
  const double kd = k;
  const double k2 = kd * kd, k3 = k2 * kd;
  const Packet p1 = splat(kd), p2 = splat(k2), p3 = splat(k3);
  Accumulators acc;
  const int pairs_end = columns / 2 * 2;
  for (int c = 0; c < pairs_end; c += 2) step_packet(xi, xk, z1, z2, z3, c, p1, p2, p3, extend, acc);
  StepProducts out = acc.total();
  for (int c = pairs_end; c < columns; ++c) step_value(xi, xk, z1, z2, z3, c, kd, k2, k3, extend, out);
  if (extend) add_to_scalars(state + 3 * columns, out, k);
  return out;
}

// step(xi, xa, state, k, true) then step(xi, xb, state, k + 1, extend_second) in one pass over the
// sums (each packet of the sums loaded and stored once for both), the same values; the scalars are
// not touched (the residuals between read them: the caller adds the products).
std::array<StepProducts, 2> two_steps(const double* xi, const double* xa, const double* xb, double* state, int columns,
                                      int k, bool extend_second) {
  double* z1 = state;
  double* z2 = state + columns;
  double* z3 = state + 2 * columns;
  const double ka = k, kb = k + 1.0;
  const double ka2 = ka * ka, ka3 = ka2 * ka, kb2 = kb * kb, kb3 = kb2 * kb;
  const Packet pa1 = splat(ka), pa2 = splat(ka2), pa3 = splat(ka3);
  const Packet pb1 = splat(kb), pb2 = splat(kb2), pb3 = splat(kb3);
  Accumulators first, second;
  const int pairs_end = columns / 2 * 2;
  for (int c = 0; c < pairs_end; c += 2) {
    Packet a1 = load(z1 + c), a2 = load(z2 + c), a3 = load(z3 + c);
    step_in_registers(load(xa + c) - load(xi + c), a1, a2, a3, pa1, pa2, pa3, true, first);
    step_in_registers(load(xb + c) - load(xi + c), a1, a2, a3, pb1, pb2, pb3, extend_second, second);
    store(z1 + c, a1);
    store(z2 + c, a2);
    store(z3 + c, a3);
  }
  std::array<StepProducts, 2> out{first.total(), second.total()};
  for (int c = pairs_end; c < columns; ++c) {
    step_value(xi, xa, z1, z2, z3, c, ka, ka2, ka3, true, out[0]);
    step_value(xi, xb, z1, z2, z3, c, kb, kb2, kb3, extend_second, out[1]);
  }
  return out;
}

// The residual at the end of length L from the state before its end frame joins and that
// frame's products.
double residual(const double* scalars, const StepProducts& p, const std::array<double, 10>& g) {
  const double value = scalars[kZZ] + g[0] * scalars[kS11] + g[1] * scalars[kS12] + g[2] * scalars[kS13] +
                       g[3] * scalars[kS22] + g[4] * scalars[kS23] + g[5] * scalars[kS33] + g[6] * p.z1d +
                       g[7] * p.z2d + g[8] * p.z3d + g[9] * p.dd;
  return std::max(0.0, value);
}

}  // namespace

double CubicCost::segment(int i, int j) const {
  if (j - i <= 2 || columns_ == 0) return 0.0;  // one interior frame: the two tangents fit it
  if (j - i > kLongSegment) return long_segment(i, j);
  std::vector<double> state(3 * static_cast<std::size_t>(columns_) + kStateScalars, 0.0);
  const double* xi = row(i);
  for (int k = 1; k < j - i; ++k) step(xi, row(i + k), state.data(), columns_, k, true);
  const StepProducts last = step(xi, row(j), state.data(), columns_, j - i, false);
  return residual(state.data() + 3 * columns_, last, terms_[static_cast<std::size_t>(j - i)].gram);
}

double CubicCost::long_segment(int i, int j) const {
  // The running sums of segment() from the interior's moments about its first frame i + 1 (the
  // chunks one by one): with k = w + 1, Z_m = sum_r C(m, r) M_r - x_i S_m, S_m = sum of k^m over
  // k = 1 .. L-1, and |z|^2 = sum x^2 - 2 x_i . M_0 + (L - 1) x_i^2; the rest in long double.
  const int length = j - i;
  const LengthTerms& t = terms_[static_cast<std::size_t>(length)];
  thread_local InteriorMoments moments;
  interior_moments(i, j, moments, true);
  const long double k = length - 1;
  const long double s1 = k * (k + 1) / 2, s2 = k * (k + 1) * (2 * k + 1) / 6, s3 = s1 * s1;
  const double* xi_row = row(i);
  const double* xj_row = row(j);
  long double chord = 0.0L, uu = 0.0L, uv = 0.0L, vv = 0.0L;
  for (int c = 0; c < columns_; ++c) {
    const long double m0 = moments.m[0][c], m1 = moments.m[1][c], m2 = moments.m[2][c], m3 = moments.m[3][c];
    const long double xi = xi_row[c];
    const long double d = static_cast<long double>(xj_row[c]) - xi;
    const long double z1 = m1 + m0 - xi * s1;
    const long double z2 = m2 + 2 * m1 + m0 - xi * s2;
    const long double z3 = m3 + 3 * m2 + 3 * m1 + m0 - xi * s3;
    const long double zz = moments.squares[c] - 2 * xi * m0 + k * xi * xi;
    const long double bu = z1 + t.u_z2 * z2 + t.u_z3 * z3 + t.u_d * d;
    const long double bv = t.v_z2 * z2 + t.v_z3 * z3 + t.v_d * d;
    chord += zz + t.r_z1 * d * z1 + t.r_d * d * d;
    uu += bu * bu;
    uv += bu * bv;
    vv += bv * bv;
  }
  return std::max(0.0, static_cast<double>(chord - (t.inv_uu * uu + 2.0L * t.inv_uv * uv + t.inv_vv * vv)));
}

void CubicCost::segment_block(int first, int j0, int j1, Eigen::MatrixXd& out, BlockWorkspace& workspace) const {
  const int m = j1 - 1 - first;  // starts first .. j1-2
  const int b = j1 - j0;         // ends j0 .. j1-1
  if (m <= 0 || b <= 0) return;
  if (out.rows() < m || out.cols() != b) out.resize(std::max<Eigen::Index>(m, 2 * out.rows()), b);
  out.topRows(m).setZero();
  if (columns_ == 0) return;
  if (detail::has_cubic_block_avx512()) {
    lane_block(first, j0, j1, out, workspace);
    return;
  }
  // Each start's state is kept between calls (blocks come with increasing ends), in a slot of its
  // own: start i in slot i mod slots. The steps are segment()'s, in the same order, so the values
  // are the same bit for bit.
  const int width = 3 * columns_ + kStateScalars;
  const int slots = static_cast<int>(workspace.running.rows());
  if (slots < m || workspace.running.cols() != width) {
    const int grown = std::max(m, 2 * slots);
    workspace.running.resize(grown, width);
    workspace.running_start.assign(static_cast<std::size_t>(grown), -1);
    workspace.running_count.assign(static_cast<std::size_t>(grown), 0);
  }
  const int capacity = static_cast<int>(workspace.running.rows());
  for (int r = 0; r < m; ++r) {
    const int i = first + r;
    const auto slot = static_cast<std::size_t>(i % capacity);
    double* state = workspace.running.row(static_cast<Eigen::Index>(slot)).data();
    int& summed = workspace.running_count[slot];
    const int needed_first = std::max(j0, i + 3) - i - 1;  // frames the first end needs
    if (workspace.running_start[slot] != i || summed > needed_first) {
      workspace.running_start[slot] = i;
      summed = 0;
      std::fill(state, state + width, 0.0);
    }
    // The interior grows by one frame per end: end j needs k = 1 .. j - i - 1. After the first
    // end, each end's step adds its own frame for the next one.
    const double* xi = row(i);
    double* scalars = state + 3 * columns_;
    for (int j = std::max(j0, i + 3); j < j1;) {
      while (summed < j - i - 1) {
        ++summed;
        step(xi, row(i + summed), state, columns_, summed, true);
      }
      const int length = j - i;
      if (j + 1 < j1) {  // two ends in one pass: frame j joins, then frame j + 1 if a later end needs it
        const bool extend_second = j + 2 < j1;
        const std::array<StepProducts, 2> products = two_steps(xi, row(j), row(j + 1), state, columns_, length, extend_second);
        out(r, j - j0) = residual(scalars, products[0], terms_[static_cast<std::size_t>(length)].gram);
        add_to_scalars(scalars, products[0], length);
        out(r, j + 1 - j0) = residual(scalars, products[1], terms_[static_cast<std::size_t>(length + 1)].gram);
        if (extend_second) add_to_scalars(scalars, products[1], length + 1);
        summed += extend_second ? 2 : 1;
        j += 2;
        continue;
      }
      const StepProducts products = step(xi, row(j), state, columns_, length, false);  // the block's last end
      out(r, j - j0) = residual(scalars, products, terms_[static_cast<std::size_t>(length)].gram);
      ++j;
    }
  }
}

// segment_block on AVX-512, eight starts per vector (cubic_block.hpp: the same steps in the same
// order, so the same values).
void CubicCost::lane_block(int first, int j0, int j1, Eigen::MatrixXd& out, BlockWorkspace& workspace) const {
  const int m = j1 - 1 - first;
  const long values = 3L * columns_ + kStateScalars;  // Z1, Z2, Z3 and the scalars, per lane
  int slots = static_cast<int>(workspace.running_start.size()) / 8;
  const auto size_for = [&](int groups) {
    return static_cast<std::size_t>(groups) * 8 * static_cast<std::size_t>(values) + 8 * static_cast<std::size_t>(columns_) + 8;
  };
  const int groups = m / 8 + 2;  // the block's groups of eight starts, one to spare for alignment
  if (slots < groups || workspace.lanes.size() != size_for(slots)) {
    slots = std::max(groups, 2 * slots);
    workspace.lanes.assign(size_for(slots), 0.0);
    workspace.running_start.assign(static_cast<std::size_t>(slots) * 8, -1);
    workspace.running_count.assign(static_cast<std::size_t>(slots) * 8, 0);
  }
  // 64-byte aligned for the vector loads: the states, then the block's start rows.
  const auto address = reinterpret_cast<std::uintptr_t>(workspace.lanes.data());
  double* states = workspace.lanes.data() + ((64 - address % 64) % 64) / sizeof(double);
  detail::CubicLanes lanes{.states = states,
                           .lane_values = values,
                           .lane_start = workspace.running_start.data(),
                           .lane_summed = workspace.running_count.data(),
                           .group_slots = slots};
  static_assert(std::is_standard_layout_v<LengthTerms> && sizeof(LengthTerms) % sizeof(double) == 0);
  const detail::CubicBlock block{.x = row(0),
                                 .columns = columns_,
                                 .gram = terms_.front().gram.data(),
                                 .gram_stride = static_cast<long>(sizeof(LengthTerms) / sizeof(double)),
                                 .first = first,
                                 .j0 = j0,
                                 .j1 = j1,
                                 .out = out.data(),
                                 .out_stride = out.rows()};
  detail::cubic_block_avx512(block, lanes, states + static_cast<long>(slots) * 8 * values);
}

void CubicCost::build_levels() {
  levels_.clear();
  if (columns_ == 0) return;
  // Block moments per column about the block's first frame b0, with x~ = x - x[b0]:
  // M_m = sum_w w^m x~[b0 + w] (m = 0..3) and Q = sum_w x~^2.
  struct Moments {
    Eigen::ArrayXXd m[4];
    Eigen::ArrayXXd q;
  };
  constexpr int kFirstSize = 8;  // smaller blocks hold a cubic exactly (4 frames or fewer fit one)
  int blocks = frames_ / kFirstSize;
  if (blocks == 0) return;
  Moments current;
  for (auto& moment : current.m) moment.setZero(columns_, blocks);
  current.q.setZero(columns_, blocks);
  for (int block = 0; block < blocks; ++block) {
    const int start = block * kFirstSize;
    const RowMap x0(row(start), columns_);
    for (int w = 1; w < kFirstSize; ++w) {
      const Eigen::ArrayXd z = RowMap(row(start + w), columns_) - x0;
      double power = 1.0;
      for (auto& moment : current.m) {
        moment.col(block) += power * z;
        power *= w;
      }
      current.q.col(block) += z.square();
    }
  }
  for (int size = kFirstSize; blocks > 0; size *= 2) {
    // The least-squares cubic in tau = w / size over the block: with G the Gram matrix of
    // (1, tau, tau^2, tau^3) and mu the moments in tau, the residual is Q - mu' G^-1 mu.
    Eigen::Matrix4d gram = Eigen::Matrix4d::Zero();
    for (int w = 0; w < size; ++w) {
      const double tau = static_cast<double>(w) / size;
      const Eigen::Vector4d v(1.0, tau, tau * tau, tau * tau * tau);
      gram += v * v.transpose();
    }
    const Eigen::LLT<Eigen::Matrix4d> cholesky(gram);
    const Eigen::Matrix4d lower = cholesky.matrixL();
    const Eigen::Matrix4d whiten = lower.inverse();
    Level level;
    level.size = size;
    level.sum_fit.assign(static_cast<std::size_t>(blocks), 0.0);
    level.max_fit.assign(static_cast<std::size_t>(blocks), 0.0);
    for (int block = 0; block < blocks; ++block) {
      double total = 0.0, largest = 0.0;
      for (int c = 0; c < columns_; ++c) {
        const Eigen::Vector4d mu(current.m[0](c, block), current.m[1](c, block) / size,
                                 current.m[2](c, block) / (static_cast<double>(size) * size),
                                 current.m[3](c, block) / (static_cast<double>(size) * size * size));
        const double q = current.q(c, block);
        // A hair below the rounded value, so that it stays a lower bound.
        const double fit = std::max(0.0, q - (whiten * mu).squaredNorm() - 1e-10 * q);
        total += fit;
        largest = std::max(largest, fit);
      }
      level.sum_fit[static_cast<std::size_t>(block)] = total;
      level.max_fit[static_cast<std::size_t>(block)] = largest;
    }
    levels_.push_back(std::move(level));
    // Merge pairs of blocks into the next level: the right block's moments about the left
    // block's first frame (w -> w + size, x~ -> x~ + delta with delta the first frames' step).
    const int parents = blocks / 2;
    if (parents == 0) break;
    Moments next;
    for (auto& moment : next.m) moment.setZero(columns_, parents);
    next.q.setZero(columns_, parents);
    const double h = size;
    std::array<double, 4> shifted_powers{};  // sum over w < size of (w + size)^m
    for (int w = 0; w < size; ++w) {
      double power = 1.0;
      for (double& sum : shifted_powers) {
        sum += power;
        power *= w + h;
      }
    }
    for (int parent = 0; parent < parents; ++parent) {
      const int left = 2 * parent, right = 2 * parent + 1;
      const Eigen::ArrayXd delta =
          RowMap(row(right * size), columns_) - RowMap(row(left * size), columns_);
      const auto& rm = current.m;
      next.m[0].col(parent) = current.m[0].col(left) + rm[0].col(right) + delta * shifted_powers[0];
      next.m[1].col(parent) = current.m[1].col(left) + rm[1].col(right) + h * rm[0].col(right) + delta * shifted_powers[1];
      next.m[2].col(parent) = current.m[2].col(left) + rm[2].col(right) + 2.0 * h * rm[1].col(right) +
                              h * h * rm[0].col(right) + delta * shifted_powers[2];
      next.m[3].col(parent) = current.m[3].col(left) + rm[3].col(right) + 3.0 * h * rm[2].col(right) +
                              3.0 * h * h * rm[1].col(right) + h * h * h * rm[0].col(right) +
                              delta * shifted_powers[3];
      next.q.col(parent) = current.q.col(left) + current.q.col(right) + 2.0 * delta * rm[0].col(right) +
                           h * delta.square();
    }
    current = std::move(next);
    blocks = parents;
  }
}

double CubicCost::block_lower_bound(int i, int j) const {
  // The interior [i + 1, j) tiled greedily from the left by the largest aligned power-of-two
  // block that starts there and fits.
  int lo = i + 1;
  const int hi = j;
  double total = 0.0;
  while (lo < hi) {
    int level = 0;  // block size 2^level
    while ((lo & ((2 << level) - 1)) == 0 && lo + (2 << level) <= hi) ++level;
    const int size = 1 << level;
    if (level >= 3 && level - 3 < static_cast<int>(levels_.size()))
      total += levels_[static_cast<std::size_t>(level - 3)].sum_fit[static_cast<std::size_t>(lo >> level)];
    lo += size;
  }
  return total;
}

std::vector<int> CubicCost::bad_window_lengths(double tolerance) const {
  std::vector<int> lengths(static_cast<std::size_t>(std::max(frames_, 0)), frames_ + 1);
  const double allowed = tolerance * tolerance;
  for (int e = 0; e < frames_; ++e)
    for (const Level& level : levels_) {
      if ((e + 1) % level.size != 0) continue;
      if (level.max_fit[static_cast<std::size_t>((e + 1) / level.size - 1)] > level.size * allowed * (1 + 1e-9)) {
        lengths[static_cast<std::size_t>(e)] = level.size;
        break;
      }
    }
  return lengths;
}

double CubicCost::key_set_direct(const base::KeySet& keys) const {
  double total = 0.0;
  for (std::size_t k = 1; k < keys.size(); ++k) {
    const int i = keys[k - 1];
    const int j = keys[k];
    for (int c = 0; c < columns_; ++c) {
      const double* samples = centred_.data() + static_cast<long>(i) * columns_ + c;
      const std::array<double, 2> tangents = fit_hermite_tangents(samples, columns_, j - i);
      for (int step = 1; step < j - i; ++step) {
        const double r = samples[static_cast<long>(step) * columns_] -
                         hermite_value(samples[0], tangents[0], samples[static_cast<long>(j - i) * columns_],
                                       tangents[1], step, j - i);
        total += r * r;
      }
    }
  }
  return total;
}

}  // namespace keyscope::extract
