#pragma once
// What can be guessed about a clip beyond what the file states: its length unit, and whether
// frame 0 is the extra T-pose that the cgspeed conversion of the CMU database puts first; how the
// position channels are used.

#include <string_view>
#include <vector>

#include "keyscope/base/angle_continuity.hpp"
#include "keyscope/extract/glitches.hpp"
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

// True when frame 0 looks like the cgspeed conversion's added T-pose: extract::first_frame_is_tpose
// (the one implementation, also behind `--tpose auto`) on the clip's rotation channels. The
// reader keeps the frame (the paper's frame counts include it); callers may skip it.
bool first_frame_is_tpose(const Clip& clip);

// The Euler filter (extract::make_angles_continuous) on the clip's own values, in place: every
// joint's triples continuous in time, the poses the same. The commands and the viewer run it
// right after reading a clip, so that interpolation, Eq. 7, every method, `reduce` and the
// viewer see continuous angles; the report says how many wraps and flips it removed.
base::AngleContinuity make_angles_continuous(Clip& clip);

// Marker glitches of the clip (extract::find_glitches); Glitch::joint indexes the clip's
// ROOTs and JOINTs without end sites (to_motion_data's order): joint_index_of_motion_joint maps
// it to Clip::joints.
std::vector<extract::Glitch> find_glitches(const Clip& clip);
int joint_index_of_motion_joint(const Clip& clip, int motion_joint);

}  // namespace keyscope::motion
