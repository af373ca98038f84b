// The chord blocks' products on AVX-512 (row_products.hpp): eight dot products per vector, each
// lane summed from k = 0 in order, multiply and add rounded apart (built with -mavx512f
// -ffp-contract=off). Plain loops and intrinsics only: no Eigen and no standard-library templates
// here, so that no inline function built for AVX-512 is shared with the rest of the program.
#include <immintrin.h>

#include "row_products_kernel.hpp"

namespace keyscope::extract::detail {
namespace {

struct Avx512 {
  static constexpr int kLanes = 8;
  using Reg = __m512d;
  static Reg zero() { return _mm512_setzero_pd(); }
  static Reg load(const double* p) { return _mm512_load_pd(p); }
  static Reg broadcast(double v) { return _mm512_set1_pd(v); }
  static Reg add(Reg a, Reg b) { return _mm512_add_pd(a, b); }
  static Reg mul(Reg a, Reg b) { return _mm512_mul_pd(a, b); }
  static void store_rows(double* out, int first_row, int rows_a, Reg value) {
    const int left = rows_a - first_row;
    const __mmask8 lanes =
        left >= kLanes ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << (left > 0 ? left : 0)) - 1u);
    _mm512_mask_storeu_pd(out, lanes, value);
  }
};

}  // namespace

void row_products_avx512(const RowProducts& p, double* pack) { row_kernel::products<Avx512>(p, pack); }

}  // namespace keyscope::extract::detail
