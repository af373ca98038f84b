#pragma once
// A clip loaded once for analysis: what `keyscope extract`, `compare`, `table`, `batch`,
// `reduce`, `render` and the viewer all start from. Its channels are held once (motion.channels;
// the skeleton keeps no frames) and its world positions once.

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/glitches.hpp"
#include "keyscope/motion/clip.hpp"
#include "keyscope/motion/diagnostic.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace keyscope::base {
class WorkerPool;
}

namespace keyscope::analysis {

// How a clip's motion is read before anything is measured (`--position-channels`,
// `--euler-filter`; docs/motion-model.md and docs/paper-readings.md, "Real motion capture").
struct MotionReading {
  motion::PositionChannels position_channels = motion::PositionChannels::Replace;
  bool euler_filter = true;  // make every joint's Euler angles continuous in time
};

// Sets the clip's position-channel reading and, with euler_filter, makes its angles continuous
// (the report in Clip::angle_filter): after reading, before any forward kinematics.
void apply_reading(motion::Clip& clip, const MotionReading& reading);

struct LoadedClip {
  std::string path;                    // as given (messages, titles)
  std::string name;                    // the file name alone
  std::vector<motion::BvhWarning> warnings;  // the reader's
  // Joints, frame time, the position-channel reading and the Euler filter's report; no frames
  // (frame_count 0, values empty): the channels are motion.channels.
  motion::Clip skeleton;
  base::MotionData motion;             // the extraction library's input
  motion::PositionMatrix positions;    // world positions of every point (joints, end sites)
  double units_to_cm = 1.0;            // from the reader's units guess
  std::string unit_name = "cm";
  // Marker glitches (extract::find_glitches), found at load whatever `--glitches` says.
  std::vector<extract::Glitch> glitches;
  // `--tpose auto`'s answer, found once (it reads every rotation channel of every frame).
  int leading_tpose_frames = 0;
  // The drawable points (the skeleton's joints and end sites, depth-first).
  std::vector<std::string> point_names;  // "End Site" for an unnamed end site
  std::vector<int> point_parents;        // -1 for a root
  std::vector<int> point_joint;          // index into motion.joints, -1 for an end site
  // The box of every point over every frame (non-finite points left out; zero when empty).
  bool bounds_known = false;
  Eigen::Vector3f bounds_min = Eigen::Vector3f::Zero();
  Eigen::Vector3f bounds_max = Eigen::Vector3f::Zero();
  // Threads for the runs a person waits for (the viewer's weight change); null (the calling
  // thread alone) unless the loader gives the clip some: the commands run clips side by side.
  std::shared_ptr<base::WorkerPool> workers;

  int frame_count() const { return motion.frame_count(); }
  int point_count() const { return static_cast<int>(point_names.size()); }
  bool has_skeleton() const { return !skeleton.joints.empty(); }
  // The skeleton with `channels` as its frames (the writer's input).
  motion::Clip clip_with_channels(const base::ChannelMatrix& channels) const;
};

// A clip already read: the reading applied, then every cache above filled. `path` names it in
// messages (the clip's source_name when empty).
std::shared_ptr<LoadedClip> load_clip(motion::Clip clip, const MotionReading& reading, std::string path = {},
                                      std::vector<motion::BvhWarning> warnings = {});
// Reads the BVH file at `path` and loads it. A file that does not read throws InputError with the
// reader's message ("<file>:<line>:<col>: ..."); its warnings are kept in the clip.
std::shared_ptr<LoadedClip> read_clip(const std::string& path, const MotionReading& reading);

// The box of every finite point of `positions` over every frame, in float (zero when none).
void measure_bounds(const motion::PositionMatrix& positions, Eigen::Vector3f& box_min, Eigen::Vector3f& box_max);

// The world positions of a channel matrix of the clip's layout (a reconstruction's), every frame.
motion::PositionMatrix positions_of(const LoadedClip& clip, const base::ChannelMatrix& channels,
                                    base::WorkerPool* workers = nullptr);

}  // namespace keyscope::analysis
