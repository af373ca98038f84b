#pragma once
// Methods on the largest error rather than the total: the error budget (fewest keys so that no
// frame is reconstructed worse than a tolerance: what MotionBuilder's key reducer, Maya's curve
// simplifier and Blender's decimate let animators set) and minimax (the key set of a given size
// with the smallest largest error, after Roberts et al.'s Salient Poses).
//
// Both use the same greedy: from each key, reach as far as the segment's largest error allows
// (found by doubling then bisecting the segment length) and put the next key there. The largest
// error of a chord segment need not grow with the segment, so the greedy is a heuristic for the
// fewest keys, not a proof; what it guarantees is the tolerance: every segment it returns was
// measured to be within it.

#include <functional>

#include "keyscope/extract/chord_cost.hpp"

namespace keyscope::extract {

// The largest error over the frames strictly between keys i and j when those frames are
// reconstructed from keys i and j alone. Any reconstruction that is local to a segment fits
// (linear channels, slerp, forward kinematics of either, done by a caller in a higher layer).
using SegmentMaxError = std::function<double(int i, int j)>;

// Linear chord, the largest absolute difference of any single column (degrees for rotation
// channels): the "--max-error 2deg" measure.
SegmentMaxError channel_max_error(const ChordCost& values);

// Linear chord of a positions matrix (frames x 3P): the largest Euclidean distance of any point.
SegmentMaxError point_max_error(const ChannelMatrix& positions);

// Fewest keys (greedy) so that every segment's largest error is <= tolerance. First and last
// frame included; 0 frames give {}, 1 frame {0}.
KeySet budget_keys(const SegmentMaxError& error, int frame_count, double tolerance);

// The largest error of a key set (the max over its segments).
double key_set_max_error(const SegmentMaxError& error, const KeySet& keys);

struct MinimaxResult {
  KeySet keys;
  double max_error = 0.0;  // key_set_max_error(keys)
};

// Minimax for a key count (clamped to [min(2, N), N]): bisects the tolerance for the smallest
// one whose greedy set has at most key_count keys, then fills any keys left at the worst frames.
MinimaxResult minimax_keys(const SegmentMaxError& error, int frame_count, int key_count);

}  // namespace keyscope::extract
