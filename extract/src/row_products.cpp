// Dispatch and order of the chord blocks' products (row_products.hpp).
#include "row_products.hpp"

#include <Eigen/Core>
#include <cstdint>

namespace keyscope::extract::detail {
namespace {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Rows = Eigen::Map<const RowMajor, 0, Eigen::OuterStride<>>;
using Columns = Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

void eigen_products(const RowProducts& p) {
  const Rows a(p.a, p.rows_a, p.depth, Eigen::OuterStride<>(p.a_stride));
  const Rows b(p.b, p.rows_b, p.depth, Eigen::OuterStride<>(p.b_stride));
  Columns out(p.out, p.rows_a, p.rows_b, Eigen::OuterStride<>(p.out_stride));
  out.noalias() = a * b.transpose();
}

// Shapes that Eigen's general kernel takes (EIGEN_GEMM_TO_COEFFBASED_THRESHOLD is 20; one row
// or one column is a matrix-vector product): the only ones whose order the kernels reproduce.
bool general_kernel_shape(const RowProducts& p) {
  return p.rows_a >= 2 && p.rows_b >= 2 && p.rows_a + p.rows_b + p.depth >= 20;
}

// The two rows after the last four-row group (when two or more are left), in the columns of the
// four-column groups: Eigen's one-packet kernel sums even and odd terms apart up to the last
// multiple of 8, then adds them, then the rest in order (GeneralBlockPanelKernel.h,
// lhs_process_one_packet).
void one_packet_rows(const RowProducts& p) {
  const int first = p.rows_a & ~3;
  if (p.rows_a - first < 2) return;
  const int columns = p.rows_b & ~3;
  const int peeled = p.depth & ~7;
  for (int r = first; r < first + 2; ++r) {
    const double* a = p.a + r * p.a_stride;
    for (int c = 0; c < columns; ++c) {
      const double* b = p.b + c * p.b_stride;
      double even = 0.0, odd = 0.0;
      for (int k = 0; k < peeled; k += 2) {
        even += a[k] * b[k];
        odd += a[k + 1] * b[k + 1];
      }
      double sum = even + odd;
      for (int k = peeled; k < p.depth; ++k) sum += a[k] * b[k];
      p.out[c * p.out_stride + r] = sum;
    }
  }
}

double* aligned_pack(std::vector<double>& pack, long size) {
  pack.resize(static_cast<std::size_t>(size) + 8);
  const auto address = reinterpret_cast<std::uintptr_t>(pack.data());
  return pack.data() + ((64 - address % 64) % 64) / sizeof(double);
}

RowProductKernel detect() {
#if defined(KEYSCOPE_ROW_PRODUCTS_X86)
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx512f")) return RowProductKernel::Avx512;
  if (__builtin_cpu_supports("avx")) return RowProductKernel::Avx;
#endif
  return RowProductKernel::Eigen;
}

}  // namespace

long packed_size(int rows_a, int depth) { return static_cast<long>((rows_a + 15) & ~15) * depth; }

RowProductKernel fastest_row_product_kernel() {
  static const RowProductKernel kernel = detect();
  return kernel;
}

bool has_row_product_kernel(RowProductKernel kernel) {
  if (kernel == RowProductKernel::Eigen) return true;
  const RowProductKernel fastest = fastest_row_product_kernel();
  return fastest == RowProductKernel::Avx512 || fastest == kernel;
}

void row_products_with(RowProductKernel kernel, const RowProducts& p, std::vector<double>& pack) {
  if (p.rows_a <= 0 || p.rows_b <= 0) return;
  if (kernel == RowProductKernel::Eigen || !general_kernel_shape(p)) {
    eigen_products(p);
    return;
  }
#if defined(KEYSCOPE_ROW_PRODUCTS_X86)
  double* packed = aligned_pack(pack, packed_size(p.rows_a, p.depth));
  if (kernel == RowProductKernel::Avx512) {
    row_products_avx512(p, packed);
  } else {
    row_products_avx(p, packed);
  }
  one_packet_rows(p);
#else
  (void)pack;
  eigen_products(p);
#endif
}

void row_products(const RowProducts& p, std::vector<double>& pack) {
  row_products_with(fastest_row_product_kernel(), p, pack);
}

}  // namespace keyscope::extract::detail
