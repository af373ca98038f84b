#include "weight_presets.hpp"

#include <algorithm>
#include <cctype>

#include "keyscope/extract/distance.hpp"

namespace keyscope::viewer {
namespace {

// The UI's sliders run 0..1 with the heaviest joint at 1; the library normalises to sum 1.
std::vector<double> scaled_to_max_one(std::vector<double> weights) {
  const double top = weights.empty() ? 0.0 : *std::max_element(weights.begin(), weights.end());
  if (top > 0.0)
    for (double& w : weights) w /= top;
  return weights;
}

}  // namespace

std::vector<double> preset_weights(const LoadedClip& clip, WeightPreset preset) {
  switch (preset) {
    case WeightPreset::Equal:
      return scaled_to_max_one(extract::equal_weights(clip.motion));
    case WeightPreset::NoFingersAndThumbs: {
      std::vector<double> weights = extract::hierarchy_weights(clip.motion);
      for (std::size_t j = 0; j < weights.size(); ++j)
        if (is_finger_or_thumb(clip.motion.joints[j].name)) weights[j] = 0.0;
      return scaled_to_max_one(std::move(weights));
    }
    case WeightPreset::Hierarchy:
    case WeightPreset::Custom:
      break;
  }
  return scaled_to_max_one(extract::hierarchy_weights(clip.motion));
}

bool is_finger_or_thumb(const std::string& joint_name) {
  std::string lower(joint_name);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* part : {"finger", "thumb", "index", "middle", "ring", "pinky", "little"})
    if (lower.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace keyscope::viewer
