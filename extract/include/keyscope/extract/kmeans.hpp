#pragma once
// k-means key frames: the clustering control beside ISODATA. Frames are points in the space of
// a ChordCost's columns (rotation channels, as Eq. 1 and Eq. 7 use); Lloyd's iterations from
// centres seeded deterministically at evenly spaced frames; the key frames are the frame
// nearest each centre plus the first and last frame, which linear reconstruction needs
// (docs/paper-readings.md §7).

#include "keyscope/extract/chord_cost.hpp"

namespace keyscope::extract {

struct KMeansOptions {
  int key_count = 0;        // total keys, first and last included; clamped to [min(2, N), N]
  int max_iterations = 50;  // Lloyd iterations (stops earlier when no frame changes cluster)
};

base::KeySet kmeans_keys(const ChordCost& values, const KMeansOptions& options);

}  // namespace keyscope::extract
