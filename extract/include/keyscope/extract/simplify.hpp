#pragma once
// Curve simplification (Lim and Thalmann 2001, after Lowe 1987; Douglas-Peucker style): the
// clip is a curve in channel space; start from the first and last frame and split the segment
// holding the frame worst reconstructed by its chord at that frame, until the key count is
// reached or every frame is within the tolerance.

#include "keyscope/extract/chord_cost.hpp"

namespace keyscope::extract {

struct SimplifyOptions {
  int key_count = 0;         // stop at this many keys (0: no limit); clamped to [min(2, N), N]
  double tolerance = 0.0;    // stop when every frame's chord distance is <= this (Euclidean,
                             // over the ChordCost's columns, in their units)
};

// Keys sorted, first and last frame included. With neither limit set, returns every frame that
// is not exactly on its chord.
base::KeySet simplify_keys(const ChordCost& cost, const SimplifyOptions& options);

}  // namespace keyscope::extract
