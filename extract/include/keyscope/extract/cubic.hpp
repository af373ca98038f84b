#pragma once
// Cubic reconstruction: the curve glTF 2.0's CUBICSPLINE sampler defines, fitted to a clip
// between its key frames (docs/cubic.md).
//
// Between two keys a and b (L = b - a frames) each component p of a joint's rotation (a unit
// quaternion, built in the joint's own Euler order as slerp builds it, with its sign kept
// continuous along the frames) and of its position channels follows the cubic Hermite
//   p(s) = h00(s) p_a + h10(s) L m_a + h01(s) p_b + h11(s) L m_b,   s = (f - a) / L,
// with m_a the segment's out-tangent at a and m_b its in-tangent at b, in units per frame (glTF
// stores them per second: divide by the frame time). The rotation is normalised after
// evaluation. The two tangents of each component are the least-squares fit to the frames
// strictly between the keys (a 2 x 2 linear system), so each segment is fitted on its own and
// tangents may break at a key, as glTF's separate in- and out-tangents allow.

#include <Eigen/Core>

#include <array>
#include <vector>

#include "keyscope/base/motion_data.hpp"

namespace keyscope::base {
class WorkerPool;
}

namespace keyscope::extract {

struct JointCurve {
  int joint = -1;  // index in base::MotionData::joints
  // keys x 4 (x, y, z, w): the rotation at each key, sign-continuous along the keys, and the
  // in/out tangents in units per FRAME (d/d frame index). Empty when the joint has fewer than
  // three rotation channels. The first key's in-tangent and the last key's out-tangent are 0.
  Eigen::Matrix<double, Eigen::Dynamic, 4> rotation, rotation_in, rotation_out;
  // keys x 3 (x, y, z): the position channel values (0 for a missing axis), same tangents.
  // Empty when the joint has no position channels.
  Eigen::Matrix<double, Eigen::Dynamic, 3> translation, translation_in, translation_out;
};

// One curve per joint of `motion`, in joint order. `keys` as reconstruct() takes them (sorted,
// unique, inside the clip; throws std::invalid_argument otherwise). `workers`: joints on its
// threads (each joint's curve is computed the same way on any thread).
std::vector<JointCurve> cubic_curves(const base::MotionData& motion, const base::KeySet& keys,
                                     base::WorkerPool* workers = nullptr);

// The cubic Hermite basis at s in [0, 1]: {h00, h10, h01, h11}, with
// h00 = 2s^3 - 3s^2 + 1, h10 = s^3 - 2s^2 + s, h01 = -2s^3 + 3s^2, h11 = s^3 - s^2.
std::array<double, 4> hermite_basis(double s);

// The value at frame offset `step` (0..length) of a segment of `length` frames that starts at
// `start` with out-tangent `out` and ends at `end` with in-tangent `in` (tangents per frame).
inline double hermite_value(double start, double out, double end, double in, int step, int length) {
  const std::array<double, 4> h = hermite_basis(static_cast<double>(step) / static_cast<double>(length));
  return h[0] * start + h[1] * length * out + h[2] * end + h[3] * length * in;
}

// The least-squares tangents of one segment of one component: samples[0..length] are the
// values at frames a .. b (length = b - a >= 1). Returns {out-tangent at a, in-tangent at b}
// minimising the squared residual over samples[1..length-1]. When the interior has fewer than
// two frames the fit is not unique: the answer is the one nearest the chord's slope (the
// straight line), which for no interior frame is the chord itself.
std::array<double, 2> fit_hermite_tangents(const double* samples, int stride, int length);

// The rotation of every joint with three rotation channels at every frame, as quaternion
// components (x, y, z, w) with the sign kept continuous along the frames (each frame's the one
// nearer the previous frame's; frame 0 with w >= 0): frames x 4 per joint, empty for the others.
// `workers`: joints on its threads, the same values.
std::vector<Eigen::Matrix<double, Eigen::Dynamic, 4>> continuous_quaternions(const base::MotionData& motion,
                                                                          base::WorkerPool* workers = nullptr);

// Whether cubic_curves gives `joint` a rotation curve (three distinct rotation axes, each with
// a column).
bool has_rotation_curve(const base::JointChannels& joint);

}  // namespace keyscope::extract
