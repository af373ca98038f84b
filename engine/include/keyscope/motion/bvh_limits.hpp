#pragma once
// The reader's stated limits, all in one place. Passing one is an error with its own code
// (BvhErrorCode in diagnostic.hpp), never a crash or an unbounded allocation. The defaults are
// far above any real capture (CMU skeletons: 31 joints, depth 9; an hour at 120 Hz with 100
// channels is 43M values) and low enough that a hostile file cannot exhaust memory.

#include <cstddef>
#include <cstdint>

namespace keyscope::motion {

// Fixed by the grammar: six distinct channel types, none twice (CHANNELS 7 is always an error).
inline constexpr int kMaxChannelsPerJoint = 6;

struct BvhLimits {
  std::size_t max_input_bytes = std::size_t{2} << 30;      // 2 GiB of text      -> InputTooLarge
  int max_depth = 256;                                       // nested joints      -> NestingTooDeep
  int max_joints = 65536;                                    // joints + end sites -> TooManyJoints
  std::size_t max_name_length = 1024;                        // bytes per name     -> NameTooLong
  // Frames: value -> InvalidFrameCount. A frame costs its consumers memory even without channels
  // (the extraction keeps about 150 bytes of per-frame arrays, the viewer its timeline): 10
  // million frames (23 hours at 120 Hz) bound that at about 1.5 GB.
  std::int64_t max_frames = 10'000'000;
  std::int64_t max_motion_values = std::int64_t{1} << 28;   // frames x channels  -> MotionTooLarge
};

}  // namespace keyscope::motion
