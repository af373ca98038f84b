#pragma once
// The renderer's plain input (SkeletonDraw) from the motion model: a clip's points (ROOTs,
// JOINTs and End Sites, in Clip::joints order) at a frame, through forward kinematics, and the
// clip's scale from the units guess.
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "keyscope/motion/clip.hpp"
#include "keyscope/motion/forward_kinematics.hpp"
#include "keyscope/render/skeleton_renderer.hpp"

namespace keyscope::render {

// metres per file unit from motion::guess_units (e.g. 0.05644 for CMU's own unit).
float metres_per_unit(const motion::Clip& clip);

// One pose of a clip as the renderer takes it. Holds the data the SkeletonDraw spans point to:
// keep it alive while the draw is used. set_frame reuses its buffers (no allocation per frame
// beyond what forward kinematics does).
class MotionPose {
 public:
  MotionPose() = default;
  MotionPose(const motion::Clip& clip, int frame) { set_frame(clip, frame); }

  // FK of `frame` (clamped to the clip). A clip without frames gives its rest pose.
  void set_frame(const motion::Clip& clip, int frame);
  // Row `frame` of motion::world_positions_all_frames (a precomputed clip): no FK at all.
  void set_from_positions(const motion::Clip& clip, const motion::PositionMatrix& positions, int frame);

  std::span<const glm::vec3> joints() const { return joints_; }
  std::span<const int> parents() const { return parents_; }
  // A draw of this pose with the default style; set colours, offset, opacity on the result.
  SkeletonDraw draw() const;

 private:
  void set_parents(const motion::Clip& clip);
  std::vector<glm::vec3> joints_;
  std::vector<int> parents_;
};

}  // namespace keyscope::render
