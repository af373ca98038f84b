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

// One frame of a pass: its d = x[frame] - x[start] per lane, k^m, and which lanes take it (an end,
// a step that joins the sums).
struct Frame {
  const double* x;  // the frame's row
  __m512d p1, p2, p3;
  __mmask8 active, ends, extend;
};

inline __m512d masked_add(__m512d s, __mmask8 mask, __m512d value) { return _mm512_mask_add_pd(s, mask, s, value); }

// One column of Frames frames on the lanes' sums at z (Z1 at z, Z2 at z + z_gap, Z3 at
// z + 2 z_gap), loaded and stored once for all of them: per frame the four products into
// sum[f], then the step joined in the lanes of its `extend` (as two_steps in cubic_cost.cpp).
template <int Frames>
inline void column_steps(int c, const double* starts, double* z, long z_gap, const Frame (&frame)[Frames],
                         Products (&sum)[Frames]) {
  __m512d a1 = _mm512_load_pd(z), a2 = _mm512_load_pd(z + z_gap), a3 = _mm512_load_pd(z + 2 * z_gap);
  const __m512d xi = _mm512_load_pd(starts);
  for (int f = 0; f < Frames; ++f) {
    const __m512d d = _mm512_sub_pd(_mm512_set1_pd(frame[f].x[c]), xi);
    sum[f].z1d = _mm512_add_pd(sum[f].z1d, _mm512_mul_pd(a1, d));
    sum[f].z2d = _mm512_add_pd(sum[f].z2d, _mm512_mul_pd(a2, d));
    sum[f].z3d = _mm512_add_pd(sum[f].z3d, _mm512_mul_pd(a3, d));
    sum[f].dd = _mm512_add_pd(sum[f].dd, _mm512_mul_pd(d, d));
    a1 = masked_add(a1, frame[f].extend, _mm512_mul_pd(frame[f].p1, d));
    a2 = masked_add(a2, frame[f].extend, _mm512_mul_pd(frame[f].p2, d));
    a3 = masked_add(a3, frame[f].extend, _mm512_mul_pd(frame[f].p3, d));
  }
  _mm512_store_pd(z, a1);
  _mm512_store_pd(z + z_gap, a2);
  _mm512_store_pd(z + 2 * z_gap, a3);
}

// A group's view of the block for one pass.
struct Group {
  const CubicBlock* block;
  double* state;  // Z1, Z2, Z3, then the seven scalars, eight lanes per value
  const double* starts;
  long z_gap;
  int start[kLanes];
};

// The lanes at an end of `frame`: the residual from the scalars before its step joins.
void residuals(const Group& g, const Frame& frame, const Products& sum, int frame_index) {
  const CubicBlock& block = *g.block;
  const double* scalars = g.state + 3 * g.z_gap;
  alignas(64) double s[7][kLanes], q[4][kLanes];
  for (int v = 0; v < 7; ++v) _mm512_store_pd(s[v], _mm512_load_pd(scalars + v * kLanes));
  _mm512_store_pd(q[0], sum.z1d);
  _mm512_store_pd(q[1], sum.z2d);
  _mm512_store_pd(q[2], sum.z3d);
  _mm512_store_pd(q[3], sum.dd);
  for (int l = 0; l < kLanes; ++l) {
    if ((frame.ends >> l & 1u) == 0) continue;
    const double* t = block.gram + static_cast<long>(frame_index - g.start[l]) * block.gram_stride;
    const double value = s[kZZ][l] + t[0] * s[kS11][l] + t[1] * s[kS12][l] + t[2] * s[kS13][l] + t[3] * s[kS22][l] +
                         t[4] * s[kS23][l] + t[5] * s[kS33][l] + t[6] * q[0][l] + t[7] * q[1][l] + t[8] * q[2][l] +
                         t[9] * q[3][l];
    block.out[static_cast<long>(frame_index - block.j0) * block.out_stride + (g.start[l] - block.first)] =
        0.0 < value ? value : 0.0;
  }
}

// add_to_scalars of cubic_cost.cpp in the lanes whose step joins.
void add_to_scalars(const Group& g, const Frame& frame, const Products& sum) {
  if (frame.extend == 0) return;
  double* scalars = g.state + 3 * g.z_gap;
  const __m512d k1 = frame.p1, k2 = frame.p2, k3 = frame.p3;
  const __m512d k4 = _mm512_mul_pd(k2, k2), k5 = _mm512_mul_pd(k4, k1), k6 = _mm512_mul_pd(k3, k3);
  const __m512d two = _mm512_set1_pd(2.0);
  const auto put = [&](int v, __m512d value) {
    double* at = scalars + v * kLanes;
    _mm512_store_pd(at, masked_add(_mm512_load_pd(at), frame.extend, value));
  };
  put(kZZ, sum.dd);
  put(kS11, _mm512_add_pd(_mm512_mul_pd(_mm512_mul_pd(two, k1), sum.z1d), _mm512_mul_pd(k2, sum.dd)));
  put(kS12, _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(k2, sum.z1d), _mm512_mul_pd(k1, sum.z2d)), _mm512_mul_pd(k3, sum.dd)));
  put(kS13, _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(k3, sum.z1d), _mm512_mul_pd(k1, sum.z3d)), _mm512_mul_pd(k4, sum.dd)));
  put(kS22, _mm512_add_pd(_mm512_mul_pd(_mm512_mul_pd(two, k2), sum.z2d), _mm512_mul_pd(k4, sum.dd)));
  put(kS23, _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(k3, sum.z2d), _mm512_mul_pd(k2, sum.z3d)), _mm512_mul_pd(k5, sum.dd)));
  put(kS33, _mm512_add_pd(_mm512_mul_pd(_mm512_mul_pd(two, k3), sum.z3d), _mm512_mul_pd(k6, sum.dd)));
}

// Frames frames from `first_frame` in one pass over the columns: the products summed over the
// even columns and the odd ones apart, added, then the odd last column; then frame by frame its
// ends' residuals and its scalars.
template <int Frames>
void pass(const Group& g, const Frame (&frame)[Frames], int first_frame, int columns) {
  const __m512d zero = _mm512_setzero_pd();
  Products even[Frames], odd[Frames];
  for (int f = 0; f < Frames; ++f) even[f] = odd[f] = {zero, zero, zero, zero};
  const int pairs_end = columns / 2 * 2;
  for (int c = 0; c < pairs_end; c += 2) {
    column_steps(c, g.starts + c * kLanes, g.state + c * kLanes, g.z_gap, frame, even);
    column_steps(c + 1, g.starts + (c + 1) * kLanes, g.state + (c + 1) * kLanes, g.z_gap, frame, odd);
  }
  Products sum[Frames];
  for (int f = 0; f < Frames; ++f)
    sum[f] = {_mm512_add_pd(even[f].z1d, odd[f].z1d), _mm512_add_pd(even[f].z2d, odd[f].z2d),
              _mm512_add_pd(even[f].z3d, odd[f].z3d), _mm512_add_pd(even[f].dd, odd[f].dd)};
  if (pairs_end < columns) {
    const int c = pairs_end;
    column_steps(c, g.starts + c * kLanes, g.state + c * kLanes, g.z_gap, frame, sum);
  }
  for (int f = 0; f < Frames; ++f) {
    if (frame[f].ends != 0) residuals(g, frame[f], sum[f], first_frame + f);
    add_to_scalars(g, frame[f], sum[f]);
  }
}

}  // namespace

void cubic_block_avx512(const CubicBlock& block, CubicLanes& lanes, double* starts) {
  const int columns = block.columns;
  const long values = lanes.lane_values;
  const long z_gap = static_cast<long>(columns) * kLanes;
  const int last_start = block.j1 - 2;
  for (int group = block.first / kLanes; group <= last_start / kLanes; ++group) {
    const int slot = group % lanes.group_slots;
    double* state = lanes.states + static_cast<long>(slot) * kLanes * values;
    int* lane_start = lanes.lane_start + slot * kLanes;
    int* lane_summed = lanes.lane_summed + slot * kLanes;
    // Each lane's start, its first end, and the first frame its sums lack. Local arrays, which the
    // frame loop keeps in registers (the starts read through Group instead cost 7%).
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
    Group g{&block, state, starts, z_gap, {}};
    for (int l = 0; l < kLanes; ++l) g.start[l] = start[l];
    // The lanes' view of frame f: active from the first frame its sums lack, an end from its
    // first end, joining the sums unless it is the block's last end (no later end needs it).
    const auto frame_at = [&](int f) {
      Frame frame{block.x + static_cast<long>(f) * columns, {}, {}, {}, 0, 0, 0};
      alignas(64) double k_of[kLanes];
      for (int l = 0; l < kLanes; ++l) {
        k_of[l] = static_cast<double>(f - start[l]);
        if ((in_block >> l & 1u) == 0 || next[l] > f) continue;
        frame.active = static_cast<__mmask8>(frame.active | (1u << l));
        if (f >= first_end[l]) frame.ends = static_cast<__mmask8>(frame.ends | (1u << l));
      }
      frame.extend = f + 1 < block.j1 ? frame.active : static_cast<__mmask8>(0);
      frame.p1 = _mm512_load_pd(k_of);
      frame.p2 = _mm512_mul_pd(frame.p1, frame.p1);
      frame.p3 = _mm512_mul_pd(frame.p2, frame.p1);
      return frame;
    };
    // `next` moves on once per frame a lane takes, so that frame_at(f + 1) sees frame f joined.
    const auto joined = [&](const Frame& frame) {
      for (int l = 0; l < kLanes; ++l)
        if ((frame.extend >> l & 1u) != 0) ++lane_summed[l], ++next[l];
    };
    int f = frame_from;
    for (; f + 1 < block.j1; f += 2) {
      const Frame first_frame = frame_at(f);
      joined(first_frame);
      const Frame frames[2] = {first_frame, frame_at(f + 1)};
      joined(frames[1]);
      pass(g, frames, f, columns);
    }
    if (f < block.j1) {
      const Frame frames[1] = {frame_at(f)};
      joined(frames[0]);
      pass(g, frames, f, columns);
    }
  }
}

void add_moments_avx512(double* const* m, const double* const* high, const double* const* low, double delta,
                        int columns) {
  // The scalars of interior_moments' expression, as C++ groups them: (2 delta), (delta delta),
  // (3 delta), (3 delta) delta, (delta delta) delta.
  const __m512d d1 = _mm512_set1_pd(delta), d2 = _mm512_set1_pd(2 * delta), dd = _mm512_set1_pd(delta * delta);
  const __m512d d3 = _mm512_set1_pd(3 * delta), d3d = _mm512_set1_pd(3 * delta * delta);
  const __m512d ddd = _mm512_set1_pd(delta * delta * delta);
  for (int c = 0; c < columns; c += kLanes) {
    const int left = columns - c;
    const __mmask8 lanes = left >= kLanes ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << left) - 1u);
    __m512d a[4];
    for (int r = 0; r < 4; ++r) {
      a[r] = _mm512_maskz_loadu_pd(lanes, high[r] + c);
      if (low != nullptr) a[r] = _mm512_sub_pd(a[r], _mm512_maskz_loadu_pd(lanes, low[r] + c));
    }
    const auto add_to = [&](int r, __m512d value) {
      _mm512_mask_storeu_pd(m[r] + c, lanes, _mm512_add_pd(_mm512_maskz_loadu_pd(lanes, m[r] + c), value));
    };
    add_to(0, a[0]);
    add_to(1, _mm512_add_pd(a[1], _mm512_mul_pd(d1, a[0])));
    add_to(2, _mm512_add_pd(_mm512_add_pd(a[2], _mm512_mul_pd(d2, a[1])), _mm512_mul_pd(dd, a[0])));
    add_to(3, _mm512_add_pd(_mm512_add_pd(_mm512_add_pd(a[3], _mm512_mul_pd(d3, a[2])), _mm512_mul_pd(d3d, a[1])),
                            _mm512_mul_pd(ddd, a[0])));
  }
}

}  // namespace keyscope::extract::detail
