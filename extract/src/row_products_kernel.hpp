#pragma once
// The body of the x86 row-product kernels (row_products.hpp), written once for any vector width:
// row_products_avx.cpp and row_products_avx512.cpp include it, each with its own vector type in an
// anonymous namespace (so every function instantiated here stays inside that file, built for its
// instruction set). Each lane of a vector is one dot product, summed from k = 0 in order.
//
// Vector (the including file's): kLanes, Reg, zero(), load(aligned), broadcast(value), add, mul,
// and store_rows(out, first_row, rows_a, value), which writes only the lanes of rows below rows_a.

#include "row_products.hpp"

namespace keyscope::extract::detail::row_kernel {

// Rows of `a` by depth, k-major: packed[k * rows + r], rows padded with zeros to `rows`. A
// template of the vector too, as everything here: no function of this file may be shared (and
// so built for one instruction set but called from the other) between the two files.
template <class Vector>
void pack_rows(const RowProducts& p, int rows, double* packed) {
  for (int r = 0; r < p.rows_a; ++r) {
    const double* a = p.a + r * p.a_stride;
    for (int k = 0; k < p.depth; ++k) packed[static_cast<long>(k) * rows + r] = a[k];
  }
  for (int k = 0; k < p.depth; ++k)
    for (int r = p.rows_a; r < rows; ++r) packed[static_cast<long>(k) * rows + r] = 0.0;
}

// Rows [row, row + kLanes * Vectors) by columns [column, column + Columns).
template <class Vector, int Vectors, int Columns>
void tile(const RowProducts& p, const double* packed, int rows, int row, int column) {
  constexpr int kLanes = Vector::kLanes;
  typename Vector::Reg sum[Vectors][Columns];
  for (int v = 0; v < Vectors; ++v)
    for (int c = 0; c < Columns; ++c) sum[v][c] = Vector::zero();
  const double* b[Columns];
  for (int c = 0; c < Columns; ++c) b[c] = p.b + (column + c) * p.b_stride;
  const double* a = packed + row;
  for (int k = 0; k < p.depth; ++k, a += rows) {
    typename Vector::Reg x[Vectors];
    for (int v = 0; v < Vectors; ++v) x[v] = Vector::load(a + v * kLanes);
    for (int c = 0; c < Columns; ++c) {
      const typename Vector::Reg y = Vector::broadcast(b[c][k]);
      for (int v = 0; v < Vectors; ++v) sum[v][c] = Vector::add(sum[v][c], Vector::mul(x[v], y));
    }
  }
  for (int c = 0; c < Columns; ++c) {
    double* out = p.out + (column + c) * p.out_stride + row;
    for (int v = 0; v < Vectors; ++v) Vector::store_rows(out + v * kLanes, row + v * kLanes, p.rows_a, sum[v][c]);
  }
}

// Every row for Columns columns from `column`: tiles of two vectors of rows, then one.
template <class Vector, int Columns>
void column_group(const RowProducts& p, const double* packed, int rows, int column) {
  constexpr int kLanes = Vector::kLanes;
  int row = 0;
  for (; row + 2 * kLanes <= rows; row += 2 * kLanes) tile<Vector, 2, Columns>(p, packed, rows, row, column);
  if (row < rows) tile<Vector, 1, Columns>(p, packed, rows, row, column);
}

template <class Vector>
void products(const RowProducts& p, double* pack) {
  const int rows = (p.rows_a + Vector::kLanes - 1) & ~(Vector::kLanes - 1);
  pack_rows<Vector>(p, rows, pack);
  int column = 0;
  for (; column + 4 <= p.rows_b; column += 4) column_group<Vector, 4>(p, pack, rows, column);
  for (; column < p.rows_b; ++column) column_group<Vector, 1>(p, pack, rows, column);
}

}  // namespace keyscope::extract::detail::row_kernel
