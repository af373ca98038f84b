#include "keyscope/extract/methods.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "keyscope/extract/baselines.hpp"
#include "keyscope/extract/beyond.hpp"
#include "keyscope/extract/isodata.hpp"

namespace keyscope::extract {
namespace {

base::KeySet isodata_method(const base::MotionData& motion, const Settings& settings, int /*key_count*/) {
  return extract_isodata(motion, settings).keys;
}

base::KeySet uniform_method(const base::MotionData& motion, const Settings& settings, int key_count) {
  return uniform_keys(motion.frame_count(), default_key_count(motion, settings, key_count));
}

base::KeySet saliency_method(const base::MotionData& motion, const Settings& settings, int key_count) {
  return saliency_keys(motion, settings, default_key_count(motion, settings, key_count));
}

constexpr std::array kMethods{
    KeyMethod{"isodata", "the paper: adaptive threshold + ISODATA (Zhang et al.)", false, isodata_method},
    KeyMethod{"uniform", "uniform sampling at the asked count", true, uniform_method},
    KeyMethod{"saliency", "curve saliency (Bulut and Capin 2007) at the asked count", true, saliency_method},
    KeyMethod{"optimal", "exact minimum of Eq. 7's squared error at the asked count", true, optimal_method},
    KeyMethod{"minimax", "smallest largest channel error at the asked count (Salient Poses style)", true, minimax_method},
    KeyMethod{"simplify", "curve simplification (Lim and Thalmann 2001) at the asked count", true, simplify_method},
    KeyMethod{"kmeans", "frames nearest k-means centres plus the ends (clustering control)", true, kmeans_method},
};

}  // namespace

std::span<const KeyMethod> key_methods() { return kMethods; }

const KeyMethod* find_key_method(std::string_view name) {
  for (const KeyMethod& method : kMethods)
    if (method.name == name) return &method;
  return nullptr;
}

base::KeySet select_keys(std::string_view name, const base::MotionData& motion, const Settings& settings,
                   int key_count) {
  const KeyMethod* method = find_key_method(name);
  if (method == nullptr) {
    std::string known;
    for (const KeyMethod& m : kMethods) known += (known.empty() ? "" : ", ") + std::string(m.name);
    throw std::invalid_argument("unknown key-frame method '" + std::string(name) + "' (known: " + known + ")");
  }
  return method->select(motion, settings, key_count);
}

bool forces_pins(std::string_view name) { return name == "optimal"; }

base::KeySet with_pins(const base::KeySet& keys, const base::KeySet& pinned) {
  base::KeySet merged = keys;
  merged.insert(merged.end(), pinned.begin(), pinned.end());
  std::sort(merged.begin(), merged.end());
  merged.erase(std::unique(merged.begin(), merged.end()), merged.end());
  return merged;
}

base::KeySet select_keys(std::string_view name, const base::MotionData& motion, const Settings& settings,
                         int key_count, const base::KeySet& pinned) {
  if (pinned.empty()) return select_keys(name, motion, settings, key_count);
  if (name == "optimal") return optimal_method(motion, settings, key_count, pinned);
  return with_pins(select_keys(name, motion, settings, key_count), pinned);
}

int default_key_count(const base::MotionData& motion, const Settings& settings, int key_count) {
  const int frames = motion.frame_count();
  const int count = key_count > 0 ? key_count : paper_key_count(frames, motion.frame_time, settings);
  return std::clamp(count, std::min(2, frames), frames);
}

}  // namespace keyscope::extract
