#include "keyscope/extract/glitches.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "keyscope/extract/rotation.hpp"

namespace keyscope::extract {
namespace {

// The joint's rotation in every frame; `finite[f]` says whether its angles were all finite.
void joint_rotations(const base::MotionData& motion, const base::JointChannels& joint,
                     std::vector<Eigen::Quaterniond>& q, std::vector<char>& finite) {
  const Eigen::Index frames = motion.channels.rows();
  q.resize(static_cast<std::size_t>(frames));
  finite.assign(static_cast<std::size_t>(frames), 1);
  for (Eigen::Index f = 0; f < frames; ++f) {
    const double* row = motion.channels.row(f).data();
    for (int k = 0; k < joint.rotation_count; ++k)
      if (!std::isfinite(row[joint.rotation_column[static_cast<std::size_t>(joint.rotation_order[static_cast<std::size_t>(k)])]]))
        finite[static_cast<std::size_t>(f)] = 0;
    q[static_cast<std::size_t>(f)] =
        finite[static_cast<std::size_t>(f)] != 0 ? joint_quaternion(joint, row) : Eigen::Quaterniond::Identity();
  }
}

bool columns_in_range(const base::MotionData& motion, const base::JointChannels& joint) {
  for (int k = 0; k < joint.rotation_count; ++k) {
    const int column = joint.rotation_column[static_cast<std::size_t>(joint.rotation_order[static_cast<std::size_t>(k)])];
    if (column < 0 || column >= motion.channel_count()) return false;
  }
  return true;
}

}  // namespace

std::vector<Glitch> find_glitches(const base::MotionData& motion, const GlitchRule& rule) {
  std::vector<Glitch> glitches;
  const int frames = motion.frame_count();
  const int longest = std::max(1, rule.max_frames);
  if (frames < 3) return glitches;
  std::vector<Eigen::Quaterniond> q;
  std::vector<char> finite;
  std::vector<double> step;
  std::vector<double> sorted;
  for (std::size_t j = 0; j < motion.joints.size(); ++j) {
    const base::JointChannels& joint = motion.joints[j];
    if (!joint.has_rotation() || !columns_in_range(motion, joint)) continue;
    joint_rotations(motion, joint, q, finite);
    const auto at = [&](int f) -> const Eigen::Quaterniond& { return q[static_cast<std::size_t>(f)]; };
    const auto ok = [&](int f) { return finite[static_cast<std::size_t>(f)] != 0; };
    step.assign(static_cast<std::size_t>(frames - 1), 0.0);
    for (int f = 0; f + 1 < frames; ++f)
      if (ok(f) && ok(f + 1)) step[static_cast<std::size_t>(f)] = rotation_angle_degrees(at(f), at(f + 1));
    // The joint's ordinary fast motion: the 95th percentile of its steps.
    sorted = step;
    const auto p95 = sorted.begin() + static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(sorted.size() - 1));
    std::nth_element(sorted.begin(), p95, sorted.end());
    const double fast_step = rule.speed_factor * *p95;

    for (int before = 0; before + 2 < frames; ++before) {
      if (!ok(before) || step[static_cast<std::size_t>(before)] < rule.min_degrees ||
          step[static_cast<std::size_t>(before)] < fast_step)
        continue;
      for (int k = 1; k <= longest && before + k + 1 < frames; ++k) {
        const int after = before + k + 1;
        double nearest = 1e300;
        double farthest = 0.0;
        bool inside_ok = true;
        for (int g = before + 1; g < after; ++g) {
          if (!ok(g)) { inside_ok = false; break; }
          const double off = rotation_angle_degrees(at(before), at(g));
          nearest = std::min(nearest, off);
          farthest = std::max(farthest, off);
        }
        if (!inside_ok || !ok(after) || nearest < rule.min_degrees) break;  // longer ones hold these frames too
        const double back = rotation_angle_degrees(at(before), at(after));
        const double out_step = step[static_cast<std::size_t>(after - 1)];
        const double in_step = step[static_cast<std::size_t>(before)];
        if (back <= rule.return_fraction * nearest && out_step >= fast_step &&
            in_step >= rule.abrupt_fraction * farthest && out_step >= rule.abrupt_fraction * farthest) {
          glitches.push_back({static_cast<int>(j), before + 1, k, farthest});
          before = after - 1;  // the next glitch may start from the frame after this one
          break;
        }
      }
    }
  }
  return glitches;
}

void bridge_glitches(base::ChannelMatrix& channels, const std::vector<base::JointChannels>& joints,
                     const std::vector<Glitch>& glitches) {
  for (const Glitch& glitch : glitches) {
    const int before = glitch.first_frame - 1;
    const int after = glitch.first_frame + glitch.frames;
    if (glitch.joint < 0 || static_cast<std::size_t>(glitch.joint) >= joints.size() || before < 0 ||
        after >= channels.rows() || glitch.frames < 1)
      continue;
    for (const int column : joints[static_cast<std::size_t>(glitch.joint)].rotation_column) {
      if (column < 0 || column >= channels.cols()) continue;
      const double from = channels(before, column);
      const double to = channels(after, column);
      for (int f = glitch.first_frame; f < after; ++f)
        channels(f, column) = from + (to - from) * static_cast<double>(f - before) / static_cast<double>(after - before);
    }
  }
}

template <>
std::span<const std::string_view> words<GlitchHandling>() {
  static constexpr std::string_view list[] = {"auto", "keep"};
  return list;
}

std::string_view to_string(GlitchHandling v) { return word_of(v); }

}  // namespace keyscope::extract
