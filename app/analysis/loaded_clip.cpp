#include "loaded_clip.hpp"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <numeric>
#include <utility>

#include "errors.hpp"
#include "keyscope/extract/tpose.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "clip_checks.hpp"
#include "keyscope/motion/clip_analysis.hpp"

namespace keyscope::analysis {

void measure_bounds(const motion::PositionMatrix& p, Eigen::Vector3f& box_min, Eigen::Vector3f& box_max) {
  box_min.setConstant(0.0f);
  box_max.setConstant(0.0f);
  if (p.rows() == 0 || p.cols() < 3) return;
  box_min.setConstant(std::numeric_limits<float>::max());
  box_max.setConstant(std::numeric_limits<float>::lowest());
  for (Eigen::Index f = 0; f < p.rows(); ++f) {
    for (Eigen::Index c = 0; c + 2 < p.cols(); c += 3) {
      const Eigen::Vector3f q = Eigen::Vector3d(p(f, c), p(f, c + 1), p(f, c + 2)).cast<float>();
      if (!q.allFinite()) continue;
      box_min = box_min.cwiseMin(q);
      box_max = box_max.cwiseMax(q);
    }
  }
  if (box_min.x() > box_max.x()) box_min = box_max = Eigen::Vector3f::Zero();  // no finite point
}

void apply_reading(motion::Clip& clip, const MotionReading& reading) {
  clip.position_channels = reading.position_channels;
  if (reading.euler_filter) make_angles_continuous(clip);
}

motion::Clip LoadedClip::clip_with_channels(const base::ChannelMatrix& channels) const {
  motion::Clip clip = skeleton;
  clip.frame_count = static_cast<int>(channels.rows());
  clip.values.assign(channels.data(), channels.data() + channels.size());
  return clip;
}

std::shared_ptr<LoadedClip> load_clip(motion::Clip clip, const MotionReading& reading, std::string path,
                                      std::vector<motion::BvhWarning> warnings) {
  apply_reading(clip, reading);
  auto loaded = std::make_shared<LoadedClip>();
  loaded->path = path.empty() ? clip.source_name : std::move(path);
  loaded->name = std::filesystem::path(loaded->path).filename().string();
  loaded->warnings = std::move(warnings);
  loaded->motion = motion::to_motion_data(clip);
  loaded->positions = motion::world_positions_all_frames(clip);
  const motion::UnitsGuess units = motion::guess_units(clip);
  loaded->units_to_cm = motion::meters_per_unit(units.unit) * 100.0;
  loaded->unit_name = std::string(motion::unit_name(units.unit));
  loaded->glitches = extract::find_glitches(loaded->motion);
  loaded->leading_tpose_frames = extract::leading_tpose_frames(loaded->motion);
  int motion_joint = 0;
  for (const motion::Joint& joint : clip.joints) {
    loaded->point_names.push_back(joint.name.empty() ? "End Site" : joint.name);
    loaded->point_parents.push_back(joint.parent);
    loaded->point_joint.push_back(joint.is_end_site ? -1 : motion_joint++);
  }
  measure_bounds(loaded->positions, loaded->bounds_min, loaded->bounds_max);
  loaded->bounds_known = true;
  // The channels live in motion.channels alone from here on.
  clip.values.clear();
  clip.values.shrink_to_fit();
  clip.frame_count = 0;
  loaded->skeleton = std::move(clip);
  return loaded;
}

std::shared_ptr<LoadedClip> read_clip(const std::string& path, const MotionReading& reading) {
  motion::BvhReadResult read = motion::read_bvh_file(path);
  if (!read.ok())
    throw InputError(read.error ? read.error->to_string() : path + ": the file could not be read");
  return load_clip(std::move(*read.clip), reading, path, std::move(read.warnings));
}

motion::PositionMatrix positions_of(const LoadedClip& clip, const base::ChannelMatrix& channels,
                                    base::WorkerPool* workers) {
  motion::PositionMatrix out(channels.rows(), clip.positions.cols());
  std::vector<int> frames(static_cast<std::size_t>(channels.rows()));
  std::iota(frames.begin(), frames.end(), 0);
  motion::world_positions_of_frames(clip.skeleton, channels, frames, out, workers);
  return out;
}

}  // namespace keyscope::analysis
