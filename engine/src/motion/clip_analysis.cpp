#include "keyscope/motion/clip_analysis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include "keyscope/motion/forward_kinematics.hpp"

namespace keyscope::motion {

std::string_view unit_name(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Millimeters: return "mm";
    case LengthUnit::Centimeters: return "cm";
    case LengthUnit::Meters: return "m";
    case LengthUnit::Inches: return "in";
    case LengthUnit::CmuUnits: return "cmu";
  }
  return "?";
}

double meters_per_unit(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::Millimeters: return 0.001;
    case LengthUnit::Centimeters: return 0.01;
    case LengthUnit::Meters: return 1.0;
    case LengthUnit::Inches: return 0.0254;
    case LengthUnit::CmuUnits: return 0.0254 / 0.45;
  }
  return 1.0;
}

UnitsGuess guess_units(const Clip& clip) {
  UnitsGuess guess;
  const std::vector<Eigen::Vector3d> rest = rest_positions(clip);
  if (rest.empty()) return guess;
  Eigen::Vector3d low = rest.front();
  Eigen::Vector3d high = rest.front();
  for (const Eigen::Vector3d& point : rest) {
    low = low.cwiseMin(point);
    high = high.cwiseMax(point);
  }
  guess.skeleton_height = (high - low).maxCoeff();
  if (!(guess.skeleton_height > 0)) return guess;
  // The unit whose reading of the size is nearest, by ratio, to an adult's height.
  constexpr double kAdultHeightMeters = 1.7;
  constexpr std::array kUnits{LengthUnit::Millimeters, LengthUnit::Centimeters, LengthUnit::Meters,
                              LengthUnit::Inches, LengthUnit::CmuUnits};
  double best_distance = std::numeric_limits<double>::infinity();
  for (LengthUnit unit : kUnits) {
    const double distance = std::abs(std::log(guess.skeleton_height * meters_per_unit(unit) / kAdultHeightMeters));
    if (distance < best_distance) {
      best_distance = distance;
      guess.unit = unit;
    }
  }
  guess.height_in_meters = guess.skeleton_height * meters_per_unit(guess.unit);
  return guess;
}

PositionChannelUse position_channel_use(const Clip& clip) {
  PositionChannelUse use;
  for (const Joint& joint : clip.joints) {
    bool has_position = false;
    bool differs = false;
    for (const ChannelType type : joint.channels) {
      if (!is_position(type)) continue;
      has_position = true;
      differs = differs || joint.offset[static_cast<int>(channel_axis(type))] != 0.0;
    }
    use.joints_with_position_channels += has_position ? 1 : 0;
    use.joints_where_readings_differ += differs ? 1 : 0;
  }
  return use;
}

int joint_index_of_motion_joint(const Clip& clip, int motion_joint) {
  int seen = 0;
  for (std::size_t i = 0; i < clip.joints.size(); ++i) {
    if (clip.joints[i].is_end_site) continue;
    if (seen++ == motion_joint) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace keyscope::motion
