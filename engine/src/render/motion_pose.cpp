#include "keyscope/render/motion_pose.hpp"

#include <algorithm>

#include "keyscope/motion/clip_analysis.hpp"

namespace keyscope::render {

float metres_per_unit(const motion::Clip& clip) {
  return static_cast<float>(motion::meters_per_unit(motion::guess_units(clip).unit));
}

void MotionPose::set_parents(const motion::Clip& clip) {
  parents_.resize(clip.joints.size());
  for (std::size_t j = 0; j < clip.joints.size(); ++j) parents_[j] = clip.joints[j].parent;
}

void MotionPose::set_frame(const motion::Clip& clip, int frame) {
  set_parents(clip);
  const std::vector<Eigen::Vector3d> points =
      clip.frame_count > 0 ? motion::world_positions(clip, std::clamp(frame, 0, clip.frame_count - 1))
                           : motion::rest_positions(clip);
  joints_.resize(points.size());
  for (std::size_t j = 0; j < points.size(); ++j) joints_[j] = glm::vec3(points[j].x(), points[j].y(), points[j].z());
}

void MotionPose::set_from_positions(const motion::Clip& clip, const motion::PositionMatrix& positions, int frame) {
  set_parents(clip);
  const std::size_t points = clip.joints.size();
  joints_.resize(points);
  if (positions.rows() == 0 || positions.cols() < static_cast<Eigen::Index>(3 * points)) {
    std::fill(joints_.begin(), joints_.end(), glm::vec3(0.0f));
    return;
  }
  const Eigen::Index row = std::clamp<Eigen::Index>(frame, 0, positions.rows() - 1);
  for (std::size_t j = 0; j < points; ++j) {
    const auto column = static_cast<Eigen::Index>(3 * j);
    joints_[j] = glm::vec3(positions(row, column), positions(row, column + 1), positions(row, column + 2));
  }
}

SkeletonDraw MotionPose::draw() const {
  SkeletonDraw d;
  d.joints = joints_;
  d.parents = parents_;
  return d;
}

}  // namespace keyscope::render
