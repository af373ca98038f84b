#pragma once
// Reconstruction of a whole clip from a key set: what every key-frame method is judged by.
// Stable API: the "methods" work (optimal DP, minimax, curve simplification, k-means) builds on
// these functions; extend, do not change.

#include <span>
#include <string_view>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/extract/words.hpp"

namespace keyscope::extract {

enum class Interpolation {
  // Each channel interpolated linearly between the two keys around a frame: the paper's
  // reconstruction ("a sequence of the motion is reconstructed in linear interpolation").
  Linear,
  // Per joint with three rotation channels: quaternion slerp between the keys' rotations (built
  // in the joint's own rotation order), converted back to Euler angles in that order and chosen
  // among the equivalent triples as the one nearest the linear reconstruction, so the channels
  // stay comparable with the original. Position channels (root translation) stay linear.
  // Joints with fewer than three rotation channels fall back to linear.
  Slerp,
  // The curve of glTF's CUBICSPLINE sampler (cubic.hpp): per segment a cubic Hermite on each
  // joint's quaternion components (normalised after evaluation) and on its position channels,
  // with tangents fitted by least squares to the frames between the keys. Rotations go back to
  // Euler angles as slerp's do (the triple nearest the linear reconstruction). Rotation channels
  // of joints with fewer than three of them stay linear.
  Cubic,
};

template <> std::span<const std::string_view> words<Interpolation>();  // words.hpp
std::string_view to_string(Interpolation interpolation);
// "linear", "slerp" or "cubic"; returns false for anything else. The same as parse(text, out).
bool parse_interpolation(std::string_view text, Interpolation& out);

// Checks that keys are sorted, unique, inside [0, frame_count) and non-empty when frame_count > 0.
// Throws std::invalid_argument with what is wrong.
void check_key_set(const base::KeySet& keys, int frame_count);

// The full-rate reconstruction from the key frames: a frames x channels matrix. Rows at the keys
// are copied from the original exactly. Frames before the first key or after the last one hold
// that key's values. An empty clip gives an empty matrix.
base::ChannelMatrix reconstruct(const base::MotionData& motion, const base::KeySet& keys,
                          Interpolation interpolation = Interpolation::Linear);
// The same with the segments between keys shared among `workers` (each segment's rows are its
// own): the same matrix bit for bit (the viewer's weight change).
base::ChannelMatrix reconstruct(const base::MotionData& motion, const base::KeySet& keys, Interpolation interpolation,
                          base::WorkerPool* workers);
// The rows of the listed segments alone (segment k: rows keys[k] .. keys[k + 1] - 1), written
// into `out` (frames x channels); every other row is left as it is. reconstruct()'s rows bit for
// bit (it runs this on every segment): a weight change that moves a few keys rebuilds a few
// segments. The keys are checked by the caller (check_key_set).
void reconstruct_segments(const base::MotionData& motion, const base::KeySet& keys, Interpolation interpolation,
                          std::span<const int> segments, base::ChannelMatrix& out,
                          base::WorkerPool* workers = nullptr);

}  // namespace keyscope::extract
