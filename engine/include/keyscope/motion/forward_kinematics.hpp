#pragma once
// Forward kinematics on a Clip. "Points" are all entries of Clip::joints (ROOTs, JOINTs and End
// Sites) in the same order, so point i is joints[i].
//
// BVH convention used: a joint's local transform is
//     T(translation) * R(c0) * R(c1) * R(c2)
// where c0, c1, c2 are its rotation channels in the order the CHANNELS line lists them (so
// "Zrotation Yrotation Xrotation" is R = Rz * Ry * Rx) and angles are degrees. The translation
// is OFFSET with each position channel's axis set to the channel's value (Clip::position_channels
// Replace, the default) or OFFSET plus the position channels (Add); see clip.hpp. Its world
// transform is the parent's world transform times the local one. Every function below reads the
// clip's (or skeleton's) position_channels.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <span>
#include <vector>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/base/parallel.hpp"
#include "keyscope/motion/clip.hpp"

namespace keyscope::motion {

// frames x (3 * points), row-major: row f holds x, y, z of point 0, then point 1, ...
using PositionMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// The rotation a joint's channels give for one frame's values (all channels of the clip).
Eigen::Matrix3d local_rotation(const Joint& joint, std::span<const double> frame_values);
// The part of OFFSET a reading keeps: all of it under Add; under Replace, OFFSET with 0 on each
// axis the joint has a position channel for (the channel gives that component).
Eigen::Vector3d kept_offset(const Joint& joint, PositionChannels reading);
// kept_offset + the joint's position channels.
Eigen::Vector3d local_translation(const Joint& joint, std::span<const double> frame_values, PositionChannels reading);

// World transform of every point for one frame (0 <= frame < clip.frame_count).
std::vector<Eigen::Isometry3d> world_transforms(const Clip& clip, int frame);
// World position of every point for one frame.
std::vector<Eigen::Vector3d> world_positions(const Clip& clip, int frame);
// The rest pose: the skeleton the OFFSETs describe, no rotation, every joint translated by its
// OFFSET (each point is the sum of the offsets on its path). It is the pose of all-zero channels
// under Add, and of zero rotations with position channels equal to OFFSET under Replace: the same
// pose under both readings (all-zero channels under Replace would fold every bone with position
// channels to nothing).
std::vector<Eigen::Vector3d> rest_positions(const Clip& clip);
// World position of every point for every frame, frames x (3 * points). `threads` > 1 splits
// the frames into that many blocks, each on a thread of its own (the viewer's weight change;
// the CLI's batch already keeps every core busy with one clip each): the same numbers.
PositionMatrix world_positions_all_frames(const Clip& clip, int threads = 1);
// World positions of the given frames of `values` (any frames x channel_count channel matrix of
// this skeleton, e.g. a reconstruction; the skeleton's own values are not read) into the same
// rows of `positions` (already values.rows() x 3 * points; other rows are left as they are),
// with the numbers of world_positions_all_frames, the frames shared among `workers` when given.
// Throws std::invalid_argument on a shape or frame out of range.
void world_positions_of_frames(const Clip& skeleton, const base::ChannelMatrix& values, std::span<const int> frames,
                               PositionMatrix& positions, base::WorkerPool* workers = nullptr);

// World positions of the linear reconstruction (extract::reconstruct, Interpolation::Linear) of
// `original` (the clip's own channels, frames x channel_count) from `keys`, at the frames strictly
// inside the segments keys[s] .. keys[s + 1] for each s in `segments`, into those rows of
// `positions` (already original.rows() x 3 * points; every other row is left as it is: at a key,
// and before the first or after the last one, the reconstruction is the key's own row, so its
// positions are the clip's, copied by the caller).
//
// Inside a segment every channel is linear in the frame index, so the angle of a rotation
// channel advances by the same step from frame to frame: its cosine and sine follow from the
// previous frame's by the angle-addition rule (a 2x2 rotation, no sincos), the sincos taken
// afresh every kTrigReseed frames so that the rounding of the recurrence never piles up. The
// positions differ from world_positions_of_frames on the reconstructed matrix only in the last
// bits (tests/motion: within 1e-12 of the clip's extent on the CMU clips, measured 4e-15);
// translations are the reconstruction's values bit for bit. `keyscope extract` and the viewer both measure with this function.
// Throws std::invalid_argument on a shape, key set or segment out of range.
inline constexpr int kTrigReseed = 32;
void linear_reconstruction_positions(const Clip& skeleton, const base::ChannelMatrix& original,
                                     const base::KeySet& keys, std::span<const int> segments,
                                     PositionMatrix& positions, base::WorkerPool* workers = nullptr);

}  // namespace keyscope::motion
