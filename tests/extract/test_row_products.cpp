// The chord blocks' products (extract/src/row_products.hpp): every kernel this machine has gives
// the doubles of the order written down there, which is Eigen's product's, on every shape (and
// Eigen's own product on the shapes it takes down other paths).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <bit>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "row_products.hpp"

namespace keyscope::extract::detail {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The order of row_products.hpp, written out term by term.
double reference(const RowMajor& a, const RowMajor& b, int r, int c) {
  const int rows = static_cast<int>(a.rows()), columns = static_cast<int>(b.rows()), depth = static_cast<int>(a.cols());
  const int grouped_rows = rows & ~3;
  const bool one_packet = rows - grouped_rows >= 2 && r >= grouped_rows && r < grouped_rows + 2;
  double sum = 0.0;
  int k = 0;
  if (one_packet && c < (columns & ~3)) {
    double odd = 0.0;
    for (; k < (depth & ~7); k += 2) {
      sum += a(r, k) * b(c, k);
      odd += a(r, k + 1) * b(c, k + 1);
    }
    sum += odd;
  }
  for (; k < depth; ++k) sum += a(r, k) * b(c, k);
  return sum;
}

struct Shape {
  int rows, columns, depth;
};

// Random shapes around the chord's (about 130 starts, 32 or 64 ends, 70 columns), every remainder
// of four and eight, and the edges (one row, one column, tiny).
std::vector<Shape> shapes() {
  std::vector<Shape> out = {{130, 64, 70}, {130, 32, 70}, {131, 32, 73}, {129, 30, 71}, {2, 2, 16}, {1, 40, 70},
                            {40, 1, 70},   {3, 3, 3},     {5, 6, 8},     {2, 4, 15},   {6, 4, 9},  {600, 70, 120}};
  std::mt19937 random(11);
  std::uniform_int_distribution<int> rows(1, 300), columns(1, 80), depth(1, 130);
  for (int i = 0; i < 300; ++i) out.push_back({rows(random), columns(random), depth(random)});
  return out;
}

// Values of very different sizes per row (as the prefix rows against frames), some zeros and
// negative zeros.
RowMajor values(int rows, int depth, std::mt19937& random, double scale) {
  std::normal_distribution<double> normal;
  RowMajor m(rows, depth);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < depth; ++k) {
      const double v = normal(random) * scale * (1 + r % 7) * (r % 5 == 0 ? 1e6 : 1.0);
      m(r, k) = (r + k) % 13 == 0 ? 0.0 : (r + k) % 17 == 0 ? -0.0 : v;
    }
  return m;
}

bool same_bits(double x, double y) { return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y); }

std::vector<RowProductKernel> kernels_here() {
  std::vector<RowProductKernel> out;
  for (const RowProductKernel k : {RowProductKernel::Eigen, RowProductKernel::Avx, RowProductKernel::Avx512})
    if (has_row_product_kernel(k)) out.push_back(k);
  return out;
}

// The shapes Eigen's general kernel takes (row_products.hpp); the others go to Eigen itself.
bool general_shape(const Shape& shape) {
  return shape.rows >= 2 && shape.columns >= 2 && shape.rows + shape.columns + shape.depth >= 20;
}

TEST(RowProducts, EveryKernelGivesTheWrittenOrderBitForBit) {
  std::mt19937 random(5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Shape& shape : shapes()) {
    const RowMajor a = values(shape.rows, shape.depth, random, 1.0);
    const RowMajor b = values(shape.columns, shape.depth, random, 100.0);
    // Strides wider than the rows and the columns, as the chord's workspaces have: nothing may be
    // written outside the block.
    RowMajor a_wide = RowMajor::Constant(shape.rows, shape.depth + 3, nan);
    a_wide.leftCols(shape.depth) = a;
    const long out_stride = shape.rows + 5;
    Eigen::MatrixXd eigen(shape.rows, shape.columns);
    eigen.noalias() = a * b.transpose();
    for (const RowProductKernel kernel : kernels_here()) {
      std::vector<double> out(static_cast<std::size_t>(out_stride) * shape.columns, -7.0);
      std::vector<double> pack;
      row_products_with(kernel,
                        {.a = a_wide.data(), .a_stride = shape.depth + 3, .rows_a = shape.rows, .b = b.data(),
                         .b_stride = shape.depth, .rows_b = shape.columns, .depth = shape.depth, .out = out.data(),
                         .out_stride = out_stride},
                        pack);
      int wrong = 0, outside = 0;
      for (int c = 0; c < shape.columns; ++c)
        for (long r = 0; r < out_stride; ++r) {
          const double got = out[static_cast<std::size_t>(c * out_stride + r)];
          if (r >= shape.rows) {
            outside += got != -7.0;
          } else {
            const int row = static_cast<int>(r);
            wrong += !same_bits(got, general_shape(shape) ? reference(a, b, row, c) : eigen(row, c));
          }
        }
      EXPECT_EQ(wrong, 0) << "kernel " << static_cast<int>(kernel) << ", " << shape.rows << " x " << shape.columns
                          << " x " << shape.depth;
      EXPECT_EQ(outside, 0) << "kernel " << static_cast<int>(kernel) << " wrote outside the block";
    }
  }
}

// The order is Eigen's (the keys of the builds before the kernels): its product on the shapes its
// general kernel takes with the depth in one cache block, as the chord's blocks are here.
TEST(RowProducts, TheWrittenOrderIsEigensProduct) {
  std::mt19937 random(9);
  int compared = 0;
  for (const Shape& shape : shapes()) {
    if (!general_shape(shape)) continue;
    Eigen::Index kc = shape.depth, mc = shape.rows, nc = shape.columns;
    Eigen::internal::computeProductBlockingSizes<double, double, 1, Eigen::Index>(kc, mc, nc, 1);
    // Cut along the depth, Eigen adds partial sums: another order. Its cuts of rows and columns
    // come in multiples of its four-by-four groups and leave each sum as it is.
    if (kc < shape.depth) continue;
    const RowMajor a = values(shape.rows, shape.depth, random, 1.0);
    const RowMajor b = values(shape.columns, shape.depth, random, 100.0);
    Eigen::MatrixXd eigen(shape.rows, shape.columns);
    eigen.noalias() = a * b.transpose();
    int wrong = 0;
    for (int c = 0; c < shape.columns; ++c)
      for (int r = 0; r < shape.rows; ++r) wrong += !same_bits(eigen(r, c), reference(a, b, r, c));
    EXPECT_EQ(wrong, 0) << shape.rows << " x " << shape.columns << " x " << shape.depth;
    ++compared;
  }
  EXPECT_GT(compared, 200);
}

// Where x86 kernels are built, this machine's widest is the one chosen, and no kernel is claimed
// that the machine lacks.
TEST(RowProducts, TheFastestKernelIsOneTheMachineHas) {
  const RowProductKernel fastest = fastest_row_product_kernel();
  EXPECT_TRUE(has_row_product_kernel(fastest));
  if (fastest == RowProductKernel::Eigen) {
    EXPECT_FALSE(has_row_product_kernel(RowProductKernel::Avx512));
  }
#if defined(__x86_64__)
  __builtin_cpu_init();
  EXPECT_EQ(has_row_product_kernel(RowProductKernel::Avx512), __builtin_cpu_supports("avx512f") != 0);
#endif
}

}  // namespace
}  // namespace keyscope::extract::detail
