#pragma once
// The paper's two comparisons (its Figure 3), at a given key count.

#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/settings.hpp"

namespace keyscope::extract {

// `count` frames spread evenly: round(i * (N - 1) / (count - 1)), i = 0 .. count-1. The count
// is clamped to [min(2, N), N]; the first and last frame are always keys.
base::KeySet uniform_keys(int frames, int count);

// Curve saliency (Bulut and Capin 2007), as read in docs/paper-readings.md: every rotation channel
// is a motion curve y(t); its curvature |y''| / (1 + y'^2)^(3/2) (degrees, frames) averaged over
// the curves gives the mean curvature C(t); saliency at scale s is |G(C, s) - G(C, 2s)|, G the
// Gaussian-weighted average with standard deviation s frames, for s = 2..6 frames (at 120 Hz,
// scaled with the clip's rate like K); each scale is normalised (to [0, 1], then by the squared
// gap between its maximum and the mean of its other local maxima) and the scales summed. Keys: the
// first and last frame and the highest local maxima of the saliency, no two closer than
// N / (2 * count) frames; if the maxima run out, the middles of the widest gaps. Exactly `count`
// keys (clamped to [min(2, N), N]).
base::KeySet saliency_keys(const base::MotionData& motion, const Settings& settings, int count);

// The summed saliency curve saliency_keys works from (what a viewer would plot).
std::vector<double> curve_saliency(const base::MotionData& motion, const Settings& settings);

}  // namespace keyscope::extract
