#pragma once
// The weight presets of the viewer's joint-weight panel, as slider values (0..1, the heaviest
// joint at 1; the library normalises to sum 1).

#include <string>
#include <vector>

#include "viewer_state.hpp"

namespace keyscope::viewer {

// Hierarchy (extract::hierarchy_weights, `--weights hierarchy`), Equal, and the hierarchy with
// every finger and thumb at 0. Custom gives the hierarchy (a starting point for the sliders).
std::vector<double> preset_weights(const LoadedClip& clip, WeightPreset preset);

// Whether a joint name is a finger or a thumb (CMU: LeftFingerBase, LThumb, LeftHandIndex1...).
bool is_finger_or_thumb(const std::string& joint_name);

}  // namespace keyscope::viewer
