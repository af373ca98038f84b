#include "keyscope/extract/cubic_cost.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>

#include "keyscope/extract/cubic.hpp"

namespace keyscope::extract {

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

// One start's running sums over its interior frames k = 1, 2, ...: Z_m = sum k^m (x[i+k] - x[i])
// for m = 1..3 and |z|^2, per column; the tangent terms of the fit follow from them at any end
// (the Hermite's residual is that of the chord, r = z - s d with d = x[j] - x[i], minus its
// projection on the two tangent terms u = L h10(s), v = L h11(s)).
struct Running {
  explicit Running(int columns)
      : z1(Eigen::ArrayXd::Zero(columns)), z2(Eigen::ArrayXd::Zero(columns)), z3(Eigen::ArrayXd::Zero(columns)),
        z(columns), d(columns), bu(columns), bv(columns) {}
  void reset() {
    z1.setZero();
    z2.setZero();
    z3.setZero();
    zz = 0.0;
  }
  Eigen::ArrayXd z1, z2, z3, z, d, bu, bv;
  double zz = 0.0;
};

}  // namespace

base::ChannelMatrix cubic_cost_values(const base::MotionData& motion, const CubicWeights& weights) {
  const auto weight = [](const std::vector<double>& list, std::size_t joint) {
    return joint < list.size() ? std::sqrt(std::max(0.0, list[joint])) : 1.0;
  };
  const std::vector<Eigen::Matrix<double, Eigen::Dynamic, 4>> quaternions = continuous_quaternions(motion);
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

CubicCost::CubicCost(const base::ChannelMatrix& values)
    : frames_(static_cast<int>(values.rows())), centred_(varying_part(values)), chord_(values) {
  columns_ = static_cast<int>(centred_.cols());
  // Per length L >= 3 the sums over the interior k = 1..L-1 of s^m, s = k / L (m = 0..6), in
  // long double: the tangent terms' normal matrix combines them with alternating signs.
  terms_.assign(static_cast<std::size_t>(std::max(frames_, 0)) + 1, LengthTerms{});
  std::array<long double, 7> power_sums{};  // sum over k = 1 .. L-1 of k^m
  for (int length = 2; length <= frames_; ++length) {
    const long double k = length - 1;
    long double kp = 1.0L;
    for (long double& sum : power_sums) {
      sum += kp;
      kp *= k;
    }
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
  }
  build_levels();
}

namespace {

// The fitted Hermite's residual of start i at end j, from its running sums over k = 1..j-i-1.
double evaluate(const base::ChannelMatrix& x, int columns, int i, int j, const auto& t, Running& run) {
  const RowMap xi(x.data() + static_cast<long>(i) * columns, columns);
  const RowMap xj(x.data() + static_cast<long>(j) * columns, columns);
  run.d = xj - xi;
  run.bu = run.z1 + t.u_z2 * run.z2 + t.u_z3 * run.z3 + t.u_d * run.d;
  run.bv = t.v_z2 * run.z2 + t.v_z3 * run.z3 + t.v_d * run.d;
  const double chord = run.zz + t.r_z1 * (run.d * run.z1).sum() + t.r_d * run.d.square().sum();
  const double projection = t.inv_uu * run.bu.square().sum() + 2.0 * t.inv_uv * (run.bu * run.bv).sum() +
                            t.inv_vv * run.bv.square().sum();
  return std::max(0.0, chord - projection);
}

// Frame i + k joins start i's interior.
void accumulate(const base::ChannelMatrix& x, int columns, int i, int k, Running& run) {
  const RowMap xi(x.data() + static_cast<long>(i) * columns, columns);
  const RowMap xk(x.data() + static_cast<long>(i + k) * columns, columns);
  const double kd = k;
  run.z = xk - xi;
  run.z1 += kd * run.z;
  run.z2 += (kd * kd) * run.z;
  run.z3 += (kd * kd * kd) * run.z;
  run.zz += run.z.square().sum();
}

}  // namespace

double CubicCost::segment(int i, int j) const {
  if (j - i <= 2 || columns_ == 0) return 0.0;  // one interior frame: the two tangents fit it
  Running run(columns_);
  for (int k = 1; k < j - i; ++k) accumulate(centred_, columns_, i, k, run);
  return evaluate(centred_, columns_, i, j, terms_[static_cast<std::size_t>(j - i)], run);
}

void CubicCost::segment_block(int first, int j0, int j1, Eigen::MatrixXd& out, BlockWorkspace& /*workspace*/) const {
  const int m = j1 - 1 - first;  // starts first .. j1-2
  const int b = j1 - j0;         // ends j0 .. j1-1
  if (m <= 0 || b <= 0) return;
  if (out.rows() < m || out.cols() != b) out.resize(std::max<Eigen::Index>(m, 2 * out.rows()), b);
  Running run(columns_);
  for (int r = 0; r < m; ++r) {
    const int i = first + r;
    run.reset();
    for (int col = 0; col < b; ++col) out(r, col) = 0.0;
    if (columns_ == 0) continue;
    // The running sums grow by one frame per end: end j needs k = 1 .. j - i - 1.
    int summed = 0;
    for (int j = std::max(j0, i + 3); j < j1; ++j) {
      while (summed < j - i - 1) accumulate(centred_, columns_, i, ++summed, run);
      out(r, j - j0) = evaluate(centred_, columns_, i, j, terms_[static_cast<std::size_t>(j - i)], run);
    }
  }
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

double CubicCost::segment_lower_bound(int i, int j) const {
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
