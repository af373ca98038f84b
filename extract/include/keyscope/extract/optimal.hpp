#pragma once
// The exact optimum: the key set of a given size, first and last frame included, whose linear
// reconstruction has the smallest total squared error (the numerator of Eq. 7,
// docs/paper-readings.md §8) over the columns a ChordCost covers (rotation channels for Eq. 7,
// or a world joint positions matrix). It is the floor every other method is measured against.
//
// Two solvers that give the same optimum:
// - optimal_keys_plain: the textbook dynamic programme over every pair of frames, O(K N^2 D)
//   (about 20 s on a 4511-frame clip). The reference for the tests.
// - optimal_keys: the same programme over a pruned segment set, exact by these three facts
//   (each proved where the code uses it):
//   1. a feasible key set of cost UB (the uniform set, then the priced programme's) bounds
//      the optimum, so a segment whose own cost exceeds UB is in no optimal key set;
//   2. a segment's cost is at least the least-squares line fit of its interior frames, which
//      never decreases as the segment grows, so each end frame j needs only the starts
//      i >= reach(j), and reach() is found with two pointers;
//   3. Lagrangian relaxation over the key count: for a price lambda per segment, the best key
//      set of any size is found in one pass; if it has exactly K keys it is optimal for K (no
//      K-key set can cost less, or it would beat it at the same price). The price is searched
//      on the concave envelope of the priced values (optimal.cpp, search_price: steps aimed
//      along a power law of the count, then secant steps; about 5 passes at the paper's
//      count, where halving took 16). When no price gives
//      exactly K (the cost is not convex in K there), the bound UB is first tightened with the
//      priced set just above K trimmed to K keys (drop the cheapest keys to remove), and the
//      best price found on the short segments is kept (any price gives a valid bound), then the
//      per-segment Lagrangian bound
//      G(i) + c(i,j) + lambda + H(j) - lambda (K-1) <= UB drops segments that cannot be in a
//      set better than UB, and the plain layered programme runs over the rest.
//   4. the fast path before all that: the priced programme on segments of at most four times
//      the mean key spacing. Its priced values G are those of the whole problem when no longer
//      segment (i, j) relaxes them (G(i) + c(i,j) + lambda >= G(j)): they then solve the
//      Bellman equations of the full graph, which have one solution. The check searches each
//      j's starts by halving ranges of frames and skips a range [a, b] when min G over it plus
//      the end-anchored bound of (b, j) (segment_cost.hpp: for the chord, the fit of the
//      interior by lines through x[j], which the chord is one of and which no start in the
//      range has smaller; for the cubic, the fit by cubics through x[j], tried after the
//      O(log N) sum of aligned blocks' cubic fits) already reaches G(j) (the old scan, which stopped only when the
//      interior line fit passed G(j) minus the smallest G of all, ran about 265 line fits per
//      frame on 01_03; the anchored fit needs about 11 per frame and check). With fact 3 this
//      certifies the capped answer. Any segment that does relax is added to the capped set and
//      the priced programme re-run (column generation) until none does.
//
// Pinned frames (forced keys, `--pin`): a key set holds a frame p exactly when none of its
// segments (i, j) has i < p < j, so the optimum among sets that hold the pins is the same
// programme over the segments that jump over no pin: each end j keeps only the starts
// i >= the last pin before j. The four facts hold over that smaller graph unchanged: fact 1
// needs a feasible set, so its bound is taken from a set that holds the pins (the uniform set
// with the pins added, trimmed back to K without dropping one); fact 2 only
// raises each end's first start, which stays non-decreasing in j; facts 3 and 4 are statements
// about shortest paths in whatever graph the programme runs on, and the relaxation search of
// fact 4 scans only the starts that graph has.

#include <cstdint>

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/segment_cost.hpp"

namespace keyscope::base {
class WorkerPool;
}

namespace keyscope::extract {

struct OptimalOptions {
  // Try the Lagrangian certificate first (fact 3). Off: always run the layered programme over
  // the pruned segments (tests use it to exercise that path).
  bool lagrangian = true;
  // Frames every key set must hold (forced keys): in any order, duplicates and the end frames
  // allowed, frames outside the clip ignored. The count then includes them.
  base::KeySet pinned;
  // Threads for the segment costs and the check of long segments (fact 4), or none: the answer
  // is the same bit for bit for any thread count (each piece is computed the same way on
  // whatever thread, and the pieces are joined in frame order).
  base::WorkerPool* workers = nullptr;
};

struct OptimalStats {
  double upper_bound = 0.0;            // cost of the feasible key set used as UB
  std::int64_t candidate_segments = 0; // segments left after facts 1 and 2
  std::int64_t layered_segments = 0;   // segments the layered programme scanned per layer (0: none)
  int lagrangian_iterations = 0;
  bool certified_by_lagrangian = false;
  int segment_cap = 0;                 // fact 4's cap when it certified the answer (0: it did not)
  std::int64_t verified_segments = 0;  // long segments fact 4 had to cost out in full
  int repair_rounds = 0;               // times fact 4 found relaxing segments, added them, re-ran
};

struct OptimalResult {
  base::KeySet keys;
  double cost = 0.0;  // ChordCost::key_set(keys)
  OptimalStats stats;
};

// key_count is clamped to [min(2, N), N], and raised to the forced keys' count (the pins and
// the two ends) when it is below it; an empty clip gives an empty key set.
// Any SegmentCost: the chord (Eq. 7, linear reconstruction) or the fitted cubic (cubic_cost.hpp);
// the facts above hold for either with its segment_lower_bound in place of the line fit.
OptimalResult optimal_keys(const SegmentCost& cost, int key_count, const OptimalOptions& options = {});
OptimalResult optimal_keys_plain(const SegmentCost& cost, int key_count, const base::KeySet& pinned = {});

// The forced keys of a clip of `frames` frames: the pins inside it, sorted and unique, with the
// first and last frame.
base::KeySet forced_keys(const base::KeySet& pinned, int frames);


}  // namespace keyscope::extract
