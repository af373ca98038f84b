#include "keyscope/extract/continuous.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <vector>

#include "keyscope/extract/rotation.hpp"

namespace keyscope::extract {
namespace {

// `value` shifted by whole turns to the one nearest `reference`; the turns in `turns`.
double nearest_turn(double value, double reference, double& turns) {
  turns = std::round((reference - value) / 360.0);
  return value + 360.0 * turns;
}

// The triple `t` shifted by whole turns, per angle, to be nearest `reference`; its squared
// distance to it and its turns.
double unwrap_triple(std::array<double, 3>& t, const std::array<double, 3>& reference, std::array<double, 3>& turns,
                     int count) {
  double squared = 0.0;
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    t[i] = nearest_turn(t[i], reference[i], turns[i]);
    const double d = t[i] - reference[i];
    squared += d * d;
  }
  return squared;
}

// The continuous sequences of a joint differ only by the form of the whole sequence and by whole
// turns per channel (both keep it continuous and every rotation the same). Of those, keep the one
// that agrees with the file on the most frames: the other form only when most frames took it, and
// per channel the whole-turn shift the most frames of the file's form share (ties: the smaller
// shift). So frame 0 follows the clip rather than the clip following frame 0 (a CMU T-pose frame
// in the other form would otherwise rewrite the whole root), and a file that is continuous
// already keeps its numbers.
void keep_nearest_the_file(Eigen::Ref<base::ChannelMatrix> channels, const std::array<Eigen::Index, 3>& column,
                           int count, const std::array<std::vector<double>, 3>& raw_values,
                           std::vector<char>& flipped_at) {
  const Eigen::Index frames = channels.rows();
  const auto raw = [&](std::size_t i, Eigen::Index f) { return raw_values[i][static_cast<std::size_t>(f)]; };
  // Frames with a non-finite angle of the joint are left as the file has them.
  std::vector<char> finite(static_cast<std::size_t>(frames), 1);
  for (int k = 0; k < count; ++k)
    for (Eigen::Index f = 0; f < frames; ++f)
      if (!std::isfinite(raw(static_cast<std::size_t>(k), f))) finite[static_cast<std::size_t>(f)] = 0;
  std::size_t flipped_frames = 0;
  for (char f : flipped_at) flipped_frames += f != 0 ? 1 : 0;
  if (count == 3 && 2 * flipped_frames > static_cast<std::size_t>(frames)) {
    for (Eigen::Index f = 0; f < frames; ++f) {
      if (finite[static_cast<std::size_t>(f)] == 0) continue;
      const std::array<double, 3> t{channels(f, column[0]), channels(f, column[1]), channels(f, column[2])};
      const std::array<double, 3> e = equivalent_triple(t);
      for (std::size_t i = 0; i < 3; ++i) channels(f, column[i]) = e[i];
      flipped_at[static_cast<std::size_t>(f)] ^= 1;
    }
  }
  // Frames in the file's form are the file's value plus whole turns: written so exactly (no
  // rounding of the double flip above), as raw + 360 * (turns - shift).
  std::map<long long, std::size_t> votes;
  std::vector<long long> turns(static_cast<std::size_t>(frames), 0);
  for (int k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    votes.clear();
    for (Eigen::Index f = 0; f < frames; ++f) {
      const double value = channels(f, column[i]);
      if (flipped_at[static_cast<std::size_t>(f)] != 0 || finite[static_cast<std::size_t>(f)] == 0) continue;
      const double whole = std::round((value - raw(i, f)) / 360.0);
      if (!(std::abs(whole) < 1e12)) continue;  // absurd angles: leave the frame as it is
      turns[static_cast<std::size_t>(f)] = static_cast<long long>(whole);
      ++votes[turns[static_cast<std::size_t>(f)]];
    }
    long long shift = 0;
    std::size_t most = 0;
    for (const auto& [t, n] : votes)
      if (n > most || (n == most && std::llabs(t) < std::llabs(shift))) {
        shift = t;
        most = n;
      }
    for (Eigen::Index f = 0; f < frames; ++f) {
      const double value = channels(f, column[i]);
      if (finite[static_cast<std::size_t>(f)] == 0) continue;
      const bool file_form =
          flipped_at[static_cast<std::size_t>(f)] == 0 && std::abs(std::round((value - raw(i, f)) / 360.0)) < 1e12;
      if (file_form)
        channels(f, column[i]) = raw(i, f) + 360.0 * static_cast<double>(turns[static_cast<std::size_t>(f)] - shift);
      else if (shift != 0)
        channels(f, column[i]) = value - 360.0 * static_cast<double>(shift);
    }
  }
}

}  // namespace

base::AngleContinuity make_angles_continuous(Eigen::Ref<base::ChannelMatrix> channels,
                                             const std::vector<base::JointChannels>& joints) {
  base::AngleContinuity report;
  const Eigen::Index frames = channels.rows();
  for (const base::JointChannels& joint : joints) {
    const int count = joint.rotation_count;
    if (count <= 0) continue;
    // The joint's columns in CHANNELS order: the triple (a, b, c) of R = R(a) R(b) R(c).
    std::array<Eigen::Index, 3> column{-1, -1, -1};
    bool in_range = true;
    for (int k = 0; k < count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      column[i] = joint.rotation_column[static_cast<std::size_t>(joint.rotation_order[i])];
      in_range = in_range && column[i] >= 0 && column[i] < channels.cols();
    }
    if (!in_range) continue;
    // Both forms exist only for three distinct axes (a joint's channels never repeat a type).
    const bool two_forms = count == 3;

    // The file's values of the joint, for the choice of the whole sequence below.
    std::array<std::vector<double>, 3> raw_values;
    std::vector<char> flipped_at(static_cast<std::size_t>(frames), 0);
    for (int k = 0; k < count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      raw_values[i].resize(static_cast<std::size_t>(frames));
      for (Eigen::Index f = 0; f < frames; ++f) raw_values[i][static_cast<std::size_t>(f)] = channels(f, column[i]);
    }
    bool have_reference = false;
    std::array<double, 3> reference{};
    std::array<double, 3> previous_turns{};
    bool previous_flipped = false;
    for (Eigen::Index f = 0; f < frames; ++f) {
      std::array<double, 3> raw{};
      bool finite = true;
      for (int k = 0; k < count; ++k) {
        raw[static_cast<std::size_t>(k)] = channels(f, column[static_cast<std::size_t>(k)]);
        finite = finite && std::isfinite(raw[static_cast<std::size_t>(k)]);
      }
      if (!finite) continue;
      if (!have_reference) {  // frame 0 (or the first finite frame) keeps the file's triple
        reference = raw;
        have_reference = true;
        continue;
      }
      std::array<double, 3> same = raw;
      std::array<double, 3> same_turns{};
      const double same_distance = unwrap_triple(same, reference, same_turns, count);
      bool flipped = false;
      std::array<double, 3> chosen = same;
      std::array<double, 3> chosen_turns = same_turns;
      if (two_forms) {
        std::array<double, 3> other = equivalent_triple(raw);
        std::array<double, 3> other_turns{};
        if (unwrap_triple(other, reference, other_turns, count) < same_distance) {
          flipped = true;
          chosen = other;
          chosen_turns = other_turns;
        }
      }
      if (flipped != previous_flipped) {
        ++report.flips;
      } else {
        for (int k = 0; k < count; ++k)
          if (chosen_turns[static_cast<std::size_t>(k)] != previous_turns[static_cast<std::size_t>(k)]) ++report.wraps;
      }
      for (int k = 0; k < count; ++k) channels(f, column[static_cast<std::size_t>(k)]) = chosen[static_cast<std::size_t>(k)];
      flipped_at[static_cast<std::size_t>(f)] = flipped ? 1 : 0;
      reference = chosen;
      previous_turns = chosen_turns;
      previous_flipped = flipped;
    }
    keep_nearest_the_file(channels, column, count, raw_values, flipped_at);
    for (int k = 0; k < count; ++k)
      for (Eigen::Index f = 0; f < frames; ++f)
        if (channels(f, column[static_cast<std::size_t>(k)]) != raw_values[static_cast<std::size_t>(k)][static_cast<std::size_t>(f)])
          ++report.changed_values;
  }
  return report;
}

}  // namespace keyscope::extract
