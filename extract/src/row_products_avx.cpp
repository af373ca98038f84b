// The chord blocks' products on AVX (row_products.hpp): four dot products per vector, each lane
// summed from k = 0 in order, multiply and add rounded apart (built with -mavx
// -ffp-contract=off). Plain loops and intrinsics only: no Eigen and no standard-library
// templates here, so that no inline function built for AVX is shared with the rest of the
// program.
#include <immintrin.h>

#include "row_products_kernel.hpp"

namespace keyscope::extract::detail {
namespace {

struct Avx {
  static constexpr int kLanes = 4;
  using Reg = __m256d;
  static Reg zero() { return _mm256_setzero_pd(); }
  static Reg load(const double* p) { return _mm256_load_pd(p); }
  static Reg broadcast(double v) { return _mm256_set1_pd(v); }
  static Reg add(Reg a, Reg b) { return _mm256_add_pd(a, b); }
  static Reg mul(Reg a, Reg b) { return _mm256_mul_pd(a, b); }
  // The lanes of rows below rows_a (sign bits, for _mm256_maskstore_pd).
  static void store_rows(double* out, int first_row, int rows_a, Reg value) {
    const long long left = rows_a - first_row;
    const __m256i lanes = _mm256_setr_epi64x(left > 0 ? -1 : 0, left > 1 ? -1 : 0, left > 2 ? -1 : 0, left > 3 ? -1 : 0);
    _mm256_maskstore_pd(out, lanes, value);
  }
};

}  // namespace

void row_products_avx(const RowProducts& p, double* pack) { row_kernel::products<Avx>(p, pack); }

}  // namespace keyscope::extract::detail
