// The cubic's cost blocks on AVX-512 (cubic_block.hpp): eight starts per vector, multiply and add
// rounded apart (built with -mavx512f -ffp-contract=off), in the order of cubic_cost.cpp's SSE2
// steps. Plain loops and intrinsics only: no Eigen and no standard-library templates here, so that
// no inline function built for AVX-512 is shared with the rest of the program.
#include <immintrin.h>

#include "cubic_block.hpp"

namespace keyscope::extract::detail {
namespace {

constexpr int kLanes = 8;
enum : int { kZZ = 0, kS11, kS12, kS13, kS22, kS23, kS33 };

struct Products {
  __m512d z1d, z2d, z3d, dd;
};

// One column's step on the lanes' sums at z (Z1 at z, Z2 at z + z_gap, Z3 at z + 2 z_gap): the
// four products into `sum`, then the step joined in the lanes of `extend`.
inline void column_step(__m512d d, double* z, long z_gap, __m512d p1, __m512d p2, __m512d p3, __mmask8 extend,
                        Products& sum) {
  const __m512d a1 = _mm512_load_pd(z), a2 = _mm512_load_pd(z + z_gap), a3 = _mm512_load_pd(z + 2 * z_gap);
  sum.z1d = _mm512_add_pd(sum.z1d, _mm512_mul_pd(a1, d));
  sum.z2d = _mm512_add_pd(sum.z2d, _mm512_mul_pd(a2, d));
  sum.z3d = _mm512_add_pd(sum.z3d, _mm512_mul_pd(a3, d));
  sum.dd = _mm512_add_pd(sum.dd, _mm512_mul_pd(d, d));
  if (extend != 0) {
    _mm512_store_pd(z, _mm512_mask_add_pd(a1, extend, a1, _mm512_mul_pd(p1, d)));
    _mm512_store_pd(z + z_gap, _mm512_mask_add_pd(a2, extend, a2, _mm512_mul_pd(p2, d)));
    _mm512_store_pd(z + 2 * z_gap, _mm512_mask_add_pd(a3, extend, a3, _mm512_mul_pd(p3, d)));
  }
}

inline __m512d masked_add(__m512d s, __mmask8 mask, __m512d value) { return _mm512_mask_add_pd(s, mask, s, value); }

}  // namespace

void cubic_block_avx512(const CubicBlock& block, CubicLanes& lanes, double* starts) {
  const int columns = block.columns;
  const long values = cubic_lane_values(columns);
  const long z_gap = static_cast<long>(columns) * kLanes;
  const int pairs_end = columns / 2 * 2;
  const int last_start = block.j1 - 2;
  for (int group = block.first / kLanes; group <= last_start / kLanes; ++group) {
    const int slot = group % lanes.group_slots;
    double* state = lanes.states + static_cast<long>(slot) * kLanes * values;
    double* scalars = state + 3 * z_gap;
    int* lane_start = lanes.lane_start + slot * kLanes;
    int* lane_summed = lanes.lane_summed + slot * kLanes;
    // Each lane's start, its first end, and the first frame its sums lack.
    int start[kLanes], first_end[kLanes], next[kLanes];
    __mmask8 in_block = 0;
    int frame_from = block.j1;
    for (int l = 0; l < kLanes; ++l) {
      const int i = group * kLanes + l;
      start[l] = i;
      first_end[l] = block.j0 > i + 3 ? block.j0 : i + 3;
      next[l] = block.j1;
      if (i < block.first || i > last_start || first_end[l] >= block.j1) continue;
      in_block = static_cast<__mmask8>(in_block | (1u << l));
      // Afresh where segment_block's SSE2 steps start afresh: another start's sums, or more frames
      // than the first end needs.
      if (lane_start[l] != i || lane_summed[l] > first_end[l] - i - 1) {
        lane_start[l] = i;
        lane_summed[l] = 0;
        for (long v = 0; v < values; ++v) state[v * kLanes + l] = 0.0;
      }
      next[l] = i + lane_summed[l] + 1;
      if (next[l] < frame_from) frame_from = next[l];
    }
    if (in_block == 0) continue;
    for (int c = 0; c < columns; ++c)
      for (int l = 0; l < kLanes; ++l)
        starts[c * kLanes + l] = (in_block >> l & 1u) != 0 ? block.x[static_cast<long>(start[l]) * columns + c] : 0.0;
    const __m512d zero = _mm512_setzero_pd();
    for (int f = frame_from; f < block.j1; ++f) {
      __mmask8 active = 0, ends = 0;
      alignas(64) double k_of[kLanes];
      for (int l = 0; l < kLanes; ++l) {
        k_of[l] = static_cast<double>(f - start[l]);
        if ((in_block >> l & 1u) == 0 || next[l] > f) continue;
        active = static_cast<__mmask8>(active | (1u << l));
        if (f >= first_end[l]) ends = static_cast<__mmask8>(ends | (1u << l));
      }
      // The block's last end does not join: no later end of this block needs it.
      const __mmask8 extend = f + 1 < block.j1 ? active : static_cast<__mmask8>(0);
      const __m512d p1 = _mm512_load_pd(k_of);
      const __m512d p2 = _mm512_mul_pd(p1, p1), p3 = _mm512_mul_pd(p2, p1);
      const double* xf = block.x + static_cast<long>(f) * columns;
      Products even{zero, zero, zero, zero}, odd{zero, zero, zero, zero};
      for (int c = 0; c < pairs_end; c += 2) {
        const __m512d d0 = _mm512_sub_pd(_mm512_set1_pd(xf[c]), _mm512_load_pd(starts + c * kLanes));
        column_step(d0, state + c * kLanes, z_gap, p1, p2, p3, extend, even);
        const __m512d d1 = _mm512_sub_pd(_mm512_set1_pd(xf[c + 1]), _mm512_load_pd(starts + (c + 1) * kLanes));
        column_step(d1, state + (c + 1) * kLanes, z_gap, p1, p2, p3, extend, odd);
      }
      Products sum{_mm512_add_pd(even.z1d, odd.z1d), _mm512_add_pd(even.z2d, odd.z2d),
                   _mm512_add_pd(even.z3d, odd.z3d), _mm512_add_pd(even.dd, odd.dd)};
      if (pairs_end < columns) {
        const int c = pairs_end;
        const __m512d d = _mm512_sub_pd(_mm512_set1_pd(xf[c]), _mm512_load_pd(starts + c * kLanes));
        column_step(d, state + c * kLanes, z_gap, p1, p2, p3, extend, sum);
      }
      // The residuals of the lanes at an end, from the scalars before this step joins.
      if (ends != 0) {
        alignas(64) double s[7][kLanes], q[4][kLanes];
        for (int v = 0; v < 7; ++v) _mm512_store_pd(s[v], _mm512_load_pd(scalars + v * kLanes));
        _mm512_store_pd(q[0], sum.z1d);
        _mm512_store_pd(q[1], sum.z2d);
        _mm512_store_pd(q[2], sum.z3d);
        _mm512_store_pd(q[3], sum.dd);
        for (int l = 0; l < kLanes; ++l) {
          if ((ends >> l & 1u) == 0) continue;
          const double* g = block.gram + static_cast<long>(f - start[l]) * block.gram_stride;
          const double value = s[kZZ][l] + g[0] * s[kS11][l] + g[1] * s[kS12][l] + g[2] * s[kS13][l] +
                               g[3] * s[kS22][l] + g[4] * s[kS23][l] + g[5] * s[kS33][l] + g[6] * q[0][l] +
                               g[7] * q[1][l] + g[8] * q[2][l] + g[9] * q[3][l];
          block.out[static_cast<long>(f - block.j0) * block.out_stride + (start[l] - block.first)] =
              0.0 < value ? value : 0.0;
        }
      }
      if (extend == 0) continue;
      // add_to_scalars, lane by lane where the step joins.
      const __m512d k1 = p1, k2 = p2, k3 = p3;
      const __m512d k4 = _mm512_mul_pd(k2, k2), k5 = _mm512_mul_pd(k4, k1), k6 = _mm512_mul_pd(k3, k3);
      const __m512d two = _mm512_set1_pd(2.0);
      double* sv = scalars;
      const auto at = [&](int v) { return _mm512_load_pd(sv + v * kLanes); };
      const auto put = [&](int v, __m512d value) { _mm512_store_pd(sv + v * kLanes, masked_add(at(v), extend, value)); };
      put(kZZ, sum.dd);
      put(kS11, _mm512_add_pd(_mm512_mul_pd(_mm512_mul_pd(two, k1), sum.z1d), _mm512_mul_pd(k2, sum.dd)));
      put(kS12, _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(k2, sum.z1d), _mm512_mul_pd(k1, sum.z2d)),
                              _mm512_mul_pd(k3, sum.dd)));
      put(kS13, _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(k3, sum.z1d), _mm512_mul_pd(k1, sum.z3d)),
                              _mm512_mul_pd(k4, sum.dd)));
      put(kS22, _mm512_add_pd(_mm512_mul_pd(_mm512_mul_pd(two, k2), sum.z2d), _mm512_mul_pd(k4, sum.dd)));
      put(kS23, _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(k3, sum.z2d), _mm512_mul_pd(k2, sum.z3d)),
                              _mm512_mul_pd(k5, sum.dd)));
      put(kS33, _mm512_add_pd(_mm512_mul_pd(_mm512_mul_pd(two, k3), sum.z3d), _mm512_mul_pd(k6, sum.dd)));
      for (int l = 0; l < kLanes; ++l)
        if ((extend >> l & 1u) != 0) ++lane_summed[l], ++next[l];
    }
  }
}

}  // namespace keyscope::extract::detail
