#pragma once
// One fuzzed extraction case, shared by the libFuzzer target (fuzz_extract.cpp) and the ctest
// regression suite that replays its seeds and the crashes it found
// (tests/corpus/test_fuzz_crashes.cpp), so that both decode the bytes the same way and check the
// same properties. The bytes choose the settings, the method (the paper's extract_isodata with
// all its intermediate results, or any method of the registry, extract/methods.hpp, at a fuzzed
// key count), the skeleton (joints, their channels and rotation orders), a value scale and the
// values. Keys must be sorted, unique, in range and non-empty for a non-empty clip; the paper's
// pipeline must also give finite numbers, the first and last frame as keys, and every frame in a
// cluster. Reconstruction from the keys: no NaN.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/continuous.hpp"
#include "keyscope/extract/error.hpp"
#include "keyscope/extract/glitches.hpp"
#include "keyscope/extract/isodata.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/extract/settings.hpp"

namespace keyscope::fuzz {

struct ExtractCase {
  extract::Settings settings;
  // What the commands do to a clip before extracting from it: the Euler filter
  // (extract/continuous.hpp) and, under --glitches auto, the glitch search whose finds the
  // pipeline bridges (extract/glitches.hpp).
  bool continuous_angles = false;
  bool bridge_glitches = false;
  int method = -1;     // index into extract::key_methods(); -1: the paper's pipeline
  int key_count = 0;   // <= 0: the method's own count
  base::MotionData motion;
};

namespace detail {
// Reads the input front to back; zeros once it runs out.
struct Bytes {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  std::uint8_t next() { return at < size ? data[at++] : 0; }
  std::size_t left() const { return size - std::min(size, at); }
};
}  // namespace detail

inline ExtractCase decode_extract_case(const std::uint8_t* data, std::size_t size) {
  using namespace base;
  using namespace extract;
  detail::Bytes in{data, size};
  ExtractCase c;
  Settings& settings = c.settings;
  const std::uint8_t choice = in.next();
  settings.weights = (choice & 1) ? WeightScheme::Equal : WeightScheme::Hierarchy;
  settings.angle_difference = (choice & 2) ? AngleDifference::Raw : AngleDifference::Wrapped;
  settings.dispersion = (choice & 4) ? Dispersion::Printed : Dispersion::Variance;
  settings.initial_classes = (choice & 8) ? InitialClasses::AdjacentCut : InitialClasses::CentreScan;
  settings.cluster_space = (choice & 16) ? ClusterSpace::Pose : ClusterSpace::Runs;
  settings.rate_scaling = (choice & 32) ? RateScaling::PerFrame : RateScaling::PerSecond;
  settings.threshold_update = (choice & 64) ? ThresholdUpdate::Static : ThresholdUpdate::Dynamic;
  settings.enforce_count_band = (choice & 128) == 0;
  settings.frames_per_cluster = 1 + in.next() % 40;
  settings.min_cluster_frames = in.next() % 40;
  // Even: the paper's pipeline with its intermediate results; odd: a registry method.
  const std::uint8_t method_byte = in.next();
  const std::size_t method_count = key_methods().size();
  c.method = method_byte % 2 ? static_cast<int>((method_byte / 2) % method_count) : -1;
  c.key_count = static_cast<int>(in.next()) - 16;

  // Skeleton: a root with 3 positions + 0..3 rotations, then up to 6 joints with 0..3 rotations
  // in an order the bytes pick, each the child of an earlier joint.
  MotionData& motion = c.motion;
  const int joint_count = 1 + in.next() % 7;
  int columns = 0;
  for (int j = 0; j < joint_count; ++j) {
    JointChannels joint;
    joint.name = "J";  // (appended, not "J" + ...: g++ 12 -O3 warns falsely on that form)
    joint.name += std::to_string(j);
    joint.parent = j == 0 ? -1 : in.next() % j;
    if (j == 0) {
      for (int axis = 0; axis < 3; ++axis) joint.position_column[axis] = columns++;
    }
    const std::uint8_t layout = in.next();
    joint.rotation_count = layout % 4;
    static constexpr Axis kOrders[6][3] = {
        {Axis::X, Axis::Y, Axis::Z}, {Axis::X, Axis::Z, Axis::Y}, {Axis::Y, Axis::X, Axis::Z},
        {Axis::Y, Axis::Z, Axis::X}, {Axis::Z, Axis::X, Axis::Y}, {Axis::Z, Axis::Y, Axis::X}};
    const auto& order = kOrders[(layout / 4) % 6];
    for (int r = 0; r < joint.rotation_count; ++r) {
      joint.rotation_order[r] = order[r];
      joint.rotation_column[static_cast<int>(order[r])] = columns++;
    }
    motion.joints.push_back(joint);
  }
  static constexpr double kScales[8] = {1e-9, 1e-3, 0.1, 1.0, 10.0, 180.0, 1e5, 1e12};
  const double scale = kScales[in.next() % 8];
  const double frame_times[4] = {1.0 / 120.0, 1.0 / 30.0, 0.01, 1.0};
  motion.frame_time = frame_times[in.next() % 4];

  // Values: int16 per channel per frame, times the scale; at most 500 frames.
  const std::size_t frame_bytes = static_cast<std::size_t>(columns) * 2;
  const int frames = static_cast<int>(std::min<std::size_t>(in.left() / frame_bytes, 500));
  motion.channels.resize(frames, columns);
  for (int f = 0; f < frames; ++f) {
    for (int col = 0; col < columns; ++col) {
      const auto high = in.next(), low = in.next();
      const auto raw = static_cast<std::int16_t>(static_cast<std::uint16_t>(high << 8 | low));
      motion.channels(f, col) = raw * scale;
    }
  }
  // The bytes left after the values (fewer than a frame's) choose what the commands do before
  // extracting; read last, so that inputs found before these choices decode as they did.
  const std::uint8_t reading = in.next();
  c.continuous_angles = (reading & 1) != 0;
  c.bridge_glitches = (reading & 2) != 0;
  settings.distance = (reading & 4) ? FrameMetric::Rotation : FrameMetric::Euler;
  return c;
}

// Runs the case and lists every property it violates (empty: all hold). Settings that do not
// validate may be refused with std::invalid_argument (a defined result); any other exception
// propagates (the fuzzer then reports a crash, a test a failure).
inline std::vector<std::string> extract_case_violations(const ExtractCase& fuzzed) {
  using namespace base;
  using namespace extract;
  std::vector<std::string> violated;
  ExtractCase c = fuzzed;
  if (c.continuous_angles) {
    const ChannelMatrix before = c.motion.channels;
    make_angles_continuous(c.motion.channels, c.motion.joints);
    // The filter moves values by whole turns and half turns only: what was finite stays finite.
    for (Eigen::Index i = 0; i < before.size(); ++i)
      if (std::isfinite(before.data()[i]) && !std::isfinite(c.motion.channels.data()[i]))
        violated.emplace_back("the Euler filter keeps finite values finite");
  }
  if (c.bridge_glitches) {
    c.settings.bridged_glitches = find_glitches(c.motion);
    for (const Glitch& g : c.settings.bridged_glitches)
      if (g.joint < 0 || static_cast<std::size_t>(g.joint) >= c.motion.joints.size() || g.frames < 1 || g.frames > 3 ||
          g.first_frame < 1 || g.first_frame + g.frames >= c.motion.frame_count() || !std::isfinite(g.size_degrees))
        violated.emplace_back("a glitch in range");
  }
  if (!violated.empty()) return violated;
  const auto require = [&](bool condition, const char* what) {
    if (!condition) violated.emplace_back(what);
  };
  const auto key_set_ok = [&](const KeySet& keys, int frames) {
    try {
      check_key_set(keys, frames);
    } catch (const std::invalid_argument& error) {
      std::string what = "check_key_set: ";
      what += error.what();
      violated.push_back(std::move(what));
    }
  };
  const auto all_finite = [](const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
  };
  const MotionData& motion = c.motion;
  const int frames = motion.frame_count();
  const Eigen::Index columns = motion.channels.cols();

  if (c.method >= 0) {
    const KeyMethod& method = key_methods()[static_cast<std::size_t>(c.method)];
    KeySet keys;
    try {
      keys = method.select(motion, c.settings, c.key_count);
    } catch (const std::invalid_argument&) {
      require(!c.settings.validate().empty(), "only invalid settings may be refused");
      return violated;
    }
    key_set_ok(keys, frames);
    require(std::is_sorted(keys.begin(), keys.end()), "keys sorted");
    if (method.honours_key_count && c.key_count > 0) {
      require(static_cast<int>(keys.size()) == std::clamp(c.key_count, std::min(2, frames), frames),
              "the asked key count");
    }
    if (violated.empty()) {
      const ChannelMatrix rebuilt = reconstruct(motion, keys, Interpolation::Linear);
      require(!rebuilt.hasNaN(), "reconstruction has no NaN");
    }
    return violated;
  }

  ExtractionResult result;
  try {
    result = extract_isodata(motion, c.settings);
  } catch (const std::invalid_argument&) {
    require(!c.settings.validate().empty(), "only invalid settings may be refused");
    return violated;
  }
  require(result.frame_count == frames, "frame count");
  const KeySet& keys = result.keys;
  require(std::is_sorted(keys.begin(), keys.end()), "keys sorted");
  require(std::adjacent_find(keys.begin(), keys.end()) == keys.end(), "keys unique");
  for (int key : keys) require(key >= 0 && key < frames, "keys in range");
  if (frames > 0) {
    require(!keys.empty() && keys.front() == 0 && keys.back() == frames - 1,
            "first and last frame are keys");
    require(result.cluster.size() == static_cast<std::size_t>(frames), "every frame clustered");
  }
  require(all_finite(result.dif), "Dif finite");
  require(all_finite(result.joint_weights), "weights finite");
  require(std::isfinite(result.O_s) && std::isfinite(result.O_c), "O_s, O_c finite");
  require(result.centres.allFinite(), "centres finite");
  for (const auto& cluster : result.clusters) {
    require(std::isfinite(cluster.dispersion), "dispersion finite");
    require(cluster.key_frame >= 0 && cluster.key_frame < frames, "cluster key in range");
  }
  key_set_ok(keys, frames);
  if (!violated.empty()) return violated;
  for (auto interpolation : {Interpolation::Linear, Interpolation::Slerp}) {
    const ChannelMatrix rebuilt = reconstruct(motion, keys, interpolation);
    require(rebuilt.rows() == frames && rebuilt.cols() == columns, "reconstruction shape");
    require(!rebuilt.hasNaN(), "reconstruction has no NaN");
    const ChannelError error = rotation_channel_error(motion, rebuilt);
    require(!std::isnan(error.eq7), "Eq. 7 not NaN");
  }
  return violated;
}

}  // namespace keyscope::fuzz
