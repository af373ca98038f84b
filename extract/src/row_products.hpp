#pragma once
// The matrix products of the chord's cost blocks (ChordCost::segment_block): every dot product of
// a row of one row-major matrix with a row of another, into a column-major block,
//   out[c * out_stride + r] = a row r . b row c,   r < rows_a, c < rows_b.
//
// Each dot product is summed in one fixed order, the one Eigen 3.4 gives `a * b.transpose()` on
// SSE2 for these shapes (the keys of every earlier build, bit for bit): its kernel (four rows by
// four columns at a time, one cache block) adds the terms one after another, from k = 0, except
// in the two rows that follow the last group of four rows when at least two are left, where,
// for the columns in groups of four, the even and odd terms below 8 floor(depth / 8) are summed
// apart, the two sums added, and the rest added in order. Vectors across rows (AVX, AVX-512,
// chosen at run time) give the same doubles as Eigen's SSE2: a lane is one dot product, every
// multiply and add rounded on its own (the kernels are built without contraction into FMA), so
// the keys do not depend on the machine. Matrix-vector shapes (one row or one column) and tiny
// ones, which Eigen takes down other paths, go to Eigen itself.

#include <vector>

namespace keyscope::extract::detail {

struct RowProducts {
  const double* a = nullptr;  // rows_a rows of `depth` values, a_stride apart
  long a_stride = 0;
  int rows_a = 0;
  const double* b = nullptr;  // rows_b rows of `depth` values, b_stride apart
  long b_stride = 0;
  int rows_b = 0;
  int depth = 0;
  double* out = nullptr;  // column c of the result at out + c * out_stride
  long out_stride = 0;
};

enum class RowProductKernel { Eigen, Avx, Avx512 };

// The fastest kernel this machine runs.
RowProductKernel fastest_row_product_kernel();
// Whether this build and machine have `kernel` (Eigen: always).
bool has_row_product_kernel(RowProductKernel kernel);

// The products by `kernel` (which must be available), `pack` a scratch buffer kept by the caller.
void row_products_with(RowProductKernel kernel, const RowProducts& p, std::vector<double>& pack);
// The products by the fastest kernel.
void row_products(const RowProducts& p, std::vector<double>& pack);

// The x86 kernels (row_products_avx*.cpp, built for their instruction sets): every dot product
// summed from k = 0 in order (from +0, as Eigen's, so never -0; Eigen then adds the sum to the
// zeroed result, which changes nothing). `pack` holds at least packed_size(rows_a, depth)
// doubles and is 64-byte aligned.
long packed_size(int rows_a, int depth);
void row_products_avx(const RowProducts& p, double* pack);
void row_products_avx512(const RowProducts& p, double* pack);

}  // namespace keyscope::extract::detail
