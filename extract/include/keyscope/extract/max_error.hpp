#pragma once
// Methods on the largest error rather than the total: the error budget (fewest keys so that no
// frame is reconstructed worse than a tolerance: what MotionBuilder's key reducer, Maya's curve
// simplifier and Blender's decimate let animators set) and minimax (the key set of a given size
// with the smallest largest error, after Roberts et al.'s Salient Poses).
//
// The largest error of a chord segment need not grow with the segment (a longer chord can fit
// better), so "reach as far as the tolerance allows" is a heuristic for the fewest keys. The
// budget is therefore exact: a breadth-first search over key frames, where each start tries every
// end until a monotone necessary condition fails: some window of the interior whose best line fit
// already exceeds what a chord within the tolerance allows (ChordCost::largest_column_line_fit).
// Minimax, which runs many budgets, bisects the tolerance over the fast greedy instead (reach by
// doubling then bisecting the segment length); every segment either returns was measured to be
// within the tolerance.

#include <functional>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/cubic_cost.hpp"

namespace keyscope::extract {

// The largest error over the frames strictly between keys i and j when those frames are
// reconstructed from keys i and j alone. Any reconstruction that is local to a segment fits
// (linear channels, slerp, forward kinematics of either, done by a caller in a higher layer).
// `stop_above`: the caller only needs to know whether the error exceeds it, so the measure may
// return any value above it as soon as one frame does (infinity: the exact largest error).
using SegmentMaxError = std::function<double(int i, int j, double stop_above)>;

// Linear chord, the largest absolute difference of any single column (degrees for rotation
// channels): the "--max-error 2deg" measure.
SegmentMaxError channel_max_error(const ChordCost& values);

// Linear chord of a positions matrix (frames x 3P): the largest Euclidean distance of any point.
SegmentMaxError point_max_error(const base::ChannelMatrix& positions);

// The fewest keys so that every segment's largest error is <= tolerance (exact). `bounds` holds
// the same values the error measures (rotation channels, or the positions matrix): every column
// of a segment within the tolerance is within it of the chord, which gives the stopping rule.
// First and last frame included; 0 frames give {}, 1 frame {0}. Among sets of the fewest keys,
// the one whose keys come earliest (breadth-first order): deterministic.
// `pinned` frames (forced keys, in any order; outside the clip ignored) are in the result, and it
// is the fewest keys among the sets that hold them: the search's segments jump over no pin (a
// set holds pin p exactly when none of its segments (i, j) has i < p < j), so each start tries
// the ends up to the next pin only. The stopping rule is a property of a segment's interior and
// stays a valid reason to stop; breadth-first search finds the fewest segments in any graph.
base::KeySet budget_keys(const SegmentMaxError& error, const ChordCost& bounds, double tolerance,
                         const base::KeySet& pinned = {});

// The same for the cubic reconstruction (cubic.hpp): `error` measures the fitted Hermite
// (cubic_channel_max_error, cubic_point_max_error) and `bounds` holds the same values; the
// stopping rules are an aligned block of frames that some column fits with no cubic within the
// tolerance (CubicCost::bad_window_lengths) and a fourth divided difference over the start's
// key and the frames up to an end, or over the interior, above what a cubic within the
// tolerance allows; a segment whose fitted Hermite (the same least-squares tangents, from
// running sums) breaks the tolerance beyond rounding, at a frame where earlier failed segments
// were worst or at its own worst frame, is not measured. Each is a necessary condition for a
// segment within the tolerance (proofs in max_error.cpp), so the result is exact for that
// measure, as above.
base::KeySet budget_keys(const SegmentMaxError& error, const CubicCost& bounds, double tolerance,
                         const base::KeySet& pinned = {});

// The fitted cubic Hermite per column (cubic.hpp's tangents) instead of the chord: the largest
// absolute difference of any column of `values` (its centred rows), and the largest Euclidean
// distance of any point of a positions matrix (frames x 3P).
SegmentMaxError cubic_channel_max_error(const CubicCost& values);
SegmentMaxError cubic_point_max_error(const base::ChannelMatrix& positions);

// The greedy (not always the fewest): from each key, the farthest end found by doubling and
// bisecting that is within the tolerance.
base::KeySet budget_keys_greedy(const SegmentMaxError& error, int frame_count, double tolerance);

// The largest error of a key set (the max over its segments).
double key_set_max_error(const SegmentMaxError& error, const base::KeySet& keys);

struct MinimaxResult {
  base::KeySet keys;
  double max_error = 0.0;  // key_set_max_error(keys)
};

// Minimax for a key count (clamped to [min(2, N), N]): bisects the tolerance for the smallest
// one whose greedy set has at most key_count keys, then fills any keys left at the worst frames.
MinimaxResult minimax_keys(const SegmentMaxError& error, int frame_count, int key_count);

}  // namespace keyscope::extract
