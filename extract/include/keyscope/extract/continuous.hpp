#pragma once
// Continuous Euler angles (what Maya and Blender call an Euler filter). BVH files write each
// joint's rotation as one of many equivalent Euler triples: exporters wrap angles into
// (-180, 180] and some switch between the two forms (a, b, c) and (a + 180, 180 - b, c + 180)
// of the same rotation. Interpolating or differencing those numbers goes the long way round (a
// thigh going 179 -> -179 turns a full circle between two keys). The filter rewrites every
// joint's triples so that they change as little as possible from frame to frame: the poses stay
// the same (by forward kinematics, within rounding), the numbers become curves.

#include <Eigen/Core>

#include <vector>

#include "keyscope/base/angle_continuity.hpp"
#include "keyscope/base/motion_data.hpp"

namespace keyscope::extract {

// In place on `channels` (frames x channels, the layout `joints` describes). Every frame after
// the first of a joint with three rotation channels takes, among the triples of its rotation in
// the joint's own order -- (a, b, c) and (a + 180, 180 - b, c + 180), each angle shifted by any
// whole number of turns -- the one nearest (Euclidean, in degrees) the previous frame's filtered
// triple; joints with one or two rotation channels are only unwrapped (each angle the one nearest
// the previous frame's, by whole turns). Ties keep the file's form. Of the continuous sequences
// this gives (they differ by the form of the whole sequence and whole turns per channel), the one
// that agrees with the file's numbers on the most frames is kept. A frame with a non-finite angle
// of the joint is left as it is and does not become the reference. Deterministic;
// O(frames x rotation channels).
//
// Because both rewrites are affine (a shift by whole turns; a -> a + 180, b -> 180 - b, c -> c +
// 180), a linear interpolation of the filtered angles is the same rotation whichever form frame 0
// has: the key-frames, Eq. 7 and the position errors of a clip do not depend on how the file
// wrote its angles.
base::AngleContinuity make_angles_continuous(Eigen::Ref<base::ChannelMatrix> channels,
                                             const std::vector<base::JointChannels>& joints);

}  // namespace keyscope::extract
