#pragma once
// The cubic's cost blocks (CubicCost::segment_block) on AVX-512: eight starts per vector, one
// lane each, where cubic_cost.cpp's SSE2 steps take one start at a time, two columns per packet.
// Every lane takes its start's steps in segment_block's order with the same operations, so the
// values are the same bit for bit:
// - the step of frame i + k: d = x[i+k] - x[i] per column, the products Z_m . d and d . d summed
//   over the columns in two partial sums, the even columns and the odd ones (the SSE2 packet's
//   two lanes), added, then the last column when the count is odd; then, when a later end needs
//   the frame, Z_m += k^m d and the seven scalars (add_to_scalars);
// - at an end, the residual from the scalars before the step joins and the step's products.
// The running sums are kept between blocks per group of eight starts (i / 8), as the SSE2 steps
// keep them per start, and started afresh where the SSE2 steps would start them afresh.

namespace keyscope::extract::detail {

struct CubicBlock {
  const double* x = nullptr;  // the centred values, row t at x + t * columns
  int columns = 0;
  const double* gram = nullptr;  // the residual's ten terms for length L at gram + L * gram_stride
  long gram_stride = 0;
  int first = 0, j0 = 0, j1 = 0;  // starts first .. j1 - 2, ends j0 .. j1 - 1
  double* out = nullptr;          // segment (i, j) at out[(j - j0) * out_stride + (i - first)]
  long out_stride = 0;
};

// The running sums of groups of eight starts, kept by the caller between blocks: group g in slot
// g mod group_slots, lane l of its values at states + slot * 8 * lane_values + v * 8 + l (Z1, Z2,
// Z3, `columns` values each, then the seven scalars: lane_values = 3 columns + 7); lane_start and
// lane_summed (8 per slot) say whose sums they are and how many frames they hold. No inline
// function is shared with cubic_block_avx512.cpp (built for AVX-512): the sizes are data here.
struct CubicLanes {
  double* states = nullptr;
  long lane_values = 0;
  int* lane_start = nullptr;
  int* lane_summed = nullptr;
  int group_slots = 0;
};


// Whether this build and machine run cubic_block_avx512.
bool has_cubic_block_avx512();
// The block's ends into out (the entries of no end untouched). `starts_scratch` holds 8 * columns
// doubles.
void cubic_block_avx512(const CubicBlock& block, CubicLanes& lanes, double* starts_scratch);

// One part of an interior's moments added (CubicCost::interior_moments' `add`): with a_r =
// high[r] - low[r] (r = 0..3; high[r] alone where low is null), per column
//   m0 += a0, m1 += a1 + delta a0, m2 += a2 + 2 delta a1 + delta^2 a0,
//   m3 += a3 + 3 delta a2 + 3 delta^2 a1 + delta^3 a0,
// every operation in the order of that expression (elementwise, so any vector width gives the
// same doubles). AVX-512 only: the caller checks has_cubic_block_avx512.
void add_moments_avx512(double* const* m, const double* const* high, const double* const* low, double delta,
                        int columns);

}  // namespace keyscope::extract::detail
