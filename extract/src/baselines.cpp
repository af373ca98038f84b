#include "keyscope/extract/baselines.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "keyscope/extract/distance.hpp"

namespace keyscope::extract {
namespace {

int clamp_count(int frames, int count) { return std::clamp(count, std::min(2, frames), frames); }

// Gaussian-weighted average of `values` with standard deviation `sigma` frames, cut at 2 sigma
// (as mesh saliency, which curve saliency adapts, does); the weights renormalised at the ends.
std::vector<double> gaussian_average(const std::vector<double>& values, double sigma) {
  const int n = static_cast<int>(values.size());
  const int radius = std::max(1, static_cast<int>(std::ceil(2.0 * sigma)));
  std::vector<double> kernel(static_cast<std::size_t>(radius + 1));
  for (int d = 0; d <= radius; ++d)
    kernel[static_cast<std::size_t>(d)] = std::exp(-0.5 * (d / sigma) * (d / sigma));
  std::vector<double> out(values.size(), 0.0);
  for (int t = 0; t < n; ++t) {
    double sum = 0.0, weight = 0.0;
    for (int s = std::max(0, t - radius); s <= std::min(n - 1, t + radius); ++s) {
      const double w = kernel[static_cast<std::size_t>(std::abs(s - t))];
      sum += w * values[static_cast<std::size_t>(s)];
      weight += w;
    }
    out[static_cast<std::size_t>(t)] = sum / weight;
  }
  return out;
}

std::vector<int> local_maxima(const std::vector<double>& values) {
  std::vector<int> maxima;
  const int n = static_cast<int>(values.size());
  for (int t = 1; t + 1 < n; ++t) {
    const double v = values[static_cast<std::size_t>(t)];
    if (v > values[static_cast<std::size_t>(t - 1)] && v >= values[static_cast<std::size_t>(t + 1)])
      maxima.push_back(t);
  }
  return maxima;
}

// Itti's normalisation operator, as mesh saliency uses it: scale to [0, 1], then multiply by
// (1 - m)^2, m the mean of the local maxima other than the global one. A map with one clear peak
// keeps its weight; a map with many similar peaks is damped.
void normalise_map(std::vector<double>& map) {
  const auto [lo, hi] = std::minmax_element(map.begin(), map.end());
  const double low = *lo, range = *hi - *lo;
  if (!(range > 0.0)) {
    std::fill(map.begin(), map.end(), 0.0);
    return;
  }
  for (double& v : map) v = (v - low) / range;
  const std::vector<int> maxima = local_maxima(map);
  double sum = 0.0;
  int others = 0;
  for (int t : maxima)
    if (map[static_cast<std::size_t>(t)] < 1.0) {
      sum += map[static_cast<std::size_t>(t)];
      ++others;
    }
  const double mean = others > 0 ? sum / others : 0.0;
  const double factor = (1.0 - mean) * (1.0 - mean);
  for (double& v : map) v *= factor;
}

}  // namespace

base::KeySet uniform_keys(int frames, int count) {
  if (frames <= 0) return {};
  count = clamp_count(frames, count);
  if (count == 1) return {0};
  base::KeySet keys(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
    keys[static_cast<std::size_t>(i)] = static_cast<int>(
        std::llround(static_cast<double>(i) * (frames - 1) / static_cast<double>(count - 1)));
  return keys;  // strictly increasing since count <= frames
}

std::vector<double> curve_saliency(const base::MotionData& motion, const Settings& settings) {
  const int n = motion.frame_count();
  std::vector<double> saliency(static_cast<std::size_t>(std::max(0, n)), 0.0);
  if (n < 3) return saliency;
  // Eq. 1, rotation reading: not followed here. Curve saliency (Bulut and Capin) is defined on
  // the motion curves themselves, the channels' Euler angles over time, whose curvature it
  // measures feature by feature; quaternion components are no such curves. So the Euler
  // features whatever Settings::distance says (the baseline as its paper has it), with the
  // angle-difference setting.
  const FrameDistance distance(motion, equal_weights(motion), settings.angle_difference, FrameMetric::Euler);
  const int dims = distance.dimension();
  if (dims == 0) return saliency;

  // Mean curvature of the motion curves at every frame (central differences, 0 at the ends).
  std::vector<double> curvature(static_cast<std::size_t>(n), 0.0);
  for (int t = 1; t + 1 < n; ++t) {
    const double* prev = distance.row(t - 1);
    const double* here = distance.row(t);
    const double* next = distance.row(t + 1);
    double total = 0.0;
    for (int k = 0; k < dims; ++k) {
      const double forward = distance.difference(next[k], here[k]);
      const double backward = distance.difference(here[k], prev[k]);
      const double first = 0.5 * (forward + backward);
      const double second = forward - backward;
      total += std::abs(second) / std::pow(1.0 + first * first, 1.5);
    }
    curvature[static_cast<std::size_t>(t)] = total / dims;
  }

  // Scales of 2..6 frames at 120 Hz, in this clip's frames.
  double factor = settings.rate_scaling == RateScaling::PerSecond
                      ? settings.reference_rate_hz * motion.frame_time
                      : 1.0;
  if (!(std::isfinite(factor) && factor > 0.0)) factor = 1.0;
  for (int scale = 2; scale <= 6; ++scale) {
    const double sigma = scale / factor;
    const std::vector<double> fine = gaussian_average(curvature, sigma);
    const std::vector<double> coarse = gaussian_average(curvature, 2.0 * sigma);
    std::vector<double> map(fine.size());
    for (std::size_t t = 0; t < map.size(); ++t) map[t] = std::abs(fine[t] - coarse[t]);
    normalise_map(map);
    for (std::size_t t = 0; t < map.size(); ++t) saliency[t] += map[t];
  }
  return saliency;
}

base::KeySet saliency_keys(const base::MotionData& motion, const Settings& settings, int count) {
  const int n = motion.frame_count();
  if (n <= 0) return {};
  count = clamp_count(n, count);
  if (count >= n) {
    base::KeySet all(static_cast<std::size_t>(n));
    std::iota(all.begin(), all.end(), 0);
    return all;
  }
  if (count == 1) return {0};
  const std::vector<double> saliency = curve_saliency(motion, settings);
  std::vector<int> maxima = local_maxima(saliency);
  std::stable_sort(maxima.begin(), maxima.end(), [&](int a, int b) {
    return saliency[static_cast<std::size_t>(a)] > saliency[static_cast<std::size_t>(b)];
  });
  // Bulut and Capin cluster neighbouring salient frames into one key; read as: no two keys
  // closer than half the mean key spacing.
  const int min_gap = std::max(1, n / (2 * count));
  std::vector<char> taken(static_cast<std::size_t>(n), 0);
  base::KeySet keys{0, n - 1};
  taken[0] = taken[static_cast<std::size_t>(n - 1)] = 1;
  auto too_close = [&](int t) {
    for (int d = -min_gap + 1; d < min_gap; ++d) {
      const int s = t + d;
      if (s >= 0 && s < n && taken[static_cast<std::size_t>(s)]) return true;
    }
    return false;
  };
  for (int t : maxima) {
    if (static_cast<int>(keys.size()) >= count) break;
    if (too_close(t)) continue;
    taken[static_cast<std::size_t>(t)] = 1;
    keys.push_back(t);
  }
  std::sort(keys.begin(), keys.end());
  // Not enough separated maxima: fill the widest gaps at their middles.
  while (static_cast<int>(keys.size()) < count) {
    std::size_t widest = 0;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i)
      if (keys[i + 1] - keys[i] > keys[widest + 1] - keys[widest]) widest = i;
    if (keys[widest + 1] - keys[widest] < 2) break;  // cannot happen while count < n
    keys.insert(keys.begin() + static_cast<std::ptrdiff_t>(widest) + 1, (keys[widest] + keys[widest + 1]) / 2);
  }
  return keys;
}

}  // namespace keyscope::extract
