// The chord blocks' products on AVX-512 (row_products.hpp): eight dot products per vector, each
// lane summed from k = 0 in order, multiply and add rounded apart (built with -mavx512f
// -ffp-contract=off). Plain loops and intrinsics only: no Eigen and no standard-library templates
// here, so that no inline function built for AVX-512 is shared with the rest of the program.
#include <immintrin.h>

#include "row_products.hpp"

namespace keyscope::extract::detail {
namespace {

constexpr int kLanes = 8;

// Rows of `a` by depth, k-major: packed[k * rows + r], rows padded with zeros to `rows`.
void pack_rows(const RowProducts& p, int rows, double* packed) {
  for (int r = 0; r < p.rows_a; ++r) {
    const double* a = p.a + r * p.a_stride;
    for (int k = 0; k < p.depth; ++k) packed[static_cast<long>(k) * rows + r] = a[k];
  }
  for (int k = 0; k < p.depth; ++k)
    for (int r = p.rows_a; r < rows; ++r) packed[static_cast<long>(k) * rows + r] = 0.0;
}

__mmask8 rows_mask(int first_row, int rows_a) {
  const int left = rows_a - first_row;
  return left >= kLanes ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << (left > 0 ? left : 0)) - 1u);
}

// Rows [row, row + kLanes * Vectors) by columns [column, column + Columns).
template <int Vectors, int Columns>
void tile(const RowProducts& p, const double* packed, int rows, int row, int column) {
  __m512d sum[Vectors][Columns];
  for (int v = 0; v < Vectors; ++v)
    for (int c = 0; c < Columns; ++c) sum[v][c] = _mm512_setzero_pd();
  const double* b[Columns];
  for (int c = 0; c < Columns; ++c) b[c] = p.b + (column + c) * p.b_stride;
  const double* a = packed + row;
  for (int k = 0; k < p.depth; ++k, a += rows) {
    __m512d x[Vectors];
    for (int v = 0; v < Vectors; ++v) x[v] = _mm512_load_pd(a + v * kLanes);
    for (int c = 0; c < Columns; ++c) {
      const __m512d y = _mm512_set1_pd(b[c][k]);
      for (int v = 0; v < Vectors; ++v) sum[v][c] = _mm512_add_pd(sum[v][c], _mm512_mul_pd(x[v], y));
    }
  }
  for (int c = 0; c < Columns; ++c) {
    double* out = p.out + (column + c) * p.out_stride + row;
    for (int v = 0; v < Vectors; ++v)
      _mm512_mask_storeu_pd(out + v * kLanes, rows_mask(row + v * kLanes, p.rows_a), sum[v][c]);
  }
}

template <int Columns>
void column_group(const RowProducts& p, const double* packed, int rows, int column) {
  int row = 0;
  for (; row + 2 * kLanes <= rows; row += 2 * kLanes) tile<2, Columns>(p, packed, rows, row, column);
  if (row < rows) tile<1, Columns>(p, packed, rows, row, column);
}

}  // namespace

void row_products_avx512(const RowProducts& p, double* pack) {
  const int rows = (p.rows_a + kLanes - 1) & ~(kLanes - 1);
  pack_rows(p, rows, pack);
  int column = 0;
  for (; column + 4 <= p.rows_b; column += 4) column_group<4>(p, pack, rows, column);
  for (; column < p.rows_b; ++column) column_group<1>(p, pack, rows, column);
}

}  // namespace keyscope::extract::detail
