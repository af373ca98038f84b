#pragma once
// What can be guessed about a clip beyond what the file states: its length unit and how the
// position channels are used. (The checks that need the key-frame library, the T-pose frame,
// the Euler filter and marker glitches, are analysis::clip_checks.hpp in app/.)

#include <string_view>

#include "keyscope/motion/clip.hpp"

namespace keyscope::motion {

enum class LengthUnit {
  Millimeters,
  Centimeters,
  Meters,
  Inches,
  // The CMU database's own unit, kept by the cgspeed BVH conversion: the ASF files say
  // ":units length 0.45", i.e. one unit is 1/0.45 inch (5.644 cm).
  CmuUnits,
};

std::string_view unit_name(LengthUnit unit);  // "cm", "m", "mm", "in", "cmu"
double meters_per_unit(LengthUnit unit);

struct UnitsGuess {
  LengthUnit unit = LengthUnit::Centimeters;
  // The skeleton's size in file units: the largest extent of the rest pose (summed offsets)
  // along x, y or z. For a standing rest pose that is the height; for a T-pose the arm span,
  // which is about the height too.
  double skeleton_height = 0.0;
  double height_in_meters = 0.0;  // skeleton_height in the guessed unit, converted
};

// The unit for which the skeleton's size is nearest (by ratio) to an adult's 1.7 m.
UnitsGuess guess_units(const Clip& clip);

// Which joints have position channels, and whether the two readings of them (PositionChannels,
// clip.hpp) pose the clip differently: they do when some joint has a position channel on an axis
// where its OFFSET is not 0 (under Add the channel moves the joint from OFFSET, under Replace
// from the parent). The CMU clips: 1 joint (the root, OFFSET 0), readings the same.
struct PositionChannelUse {
  int joints_with_position_channels = 0;
  int joints_where_readings_differ = 0;
  bool readings_differ() const { return joints_where_readings_differ > 0; }
};
PositionChannelUse position_channel_use(const Clip& clip);

// The clip's ROOTs and JOINTs without end sites are numbered in to_motion_data's order (the
// order of extract::Glitch::joint, for example): this maps such a number to Clip::joints.
int joint_index_of_motion_joint(const Clip& clip, int motion_joint);

}  // namespace keyscope::motion
