#include "analysis/run_bvh.hpp"

#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/motion/bvh_writer.hpp"

namespace keyscope::analysis {

std::string keys_json_path(const std::string& bvh_path) {
  std::filesystem::path path(bvh_path);
  if (path.extension() == ".bvh" || path.extension() == ".BVH") path.replace_extension();
  return path.string() + ".keys.json";
}

void write_run_bvh(const std::filesystem::path& path, const LoadedClip& clip, const Run& run, BvhContent content) {
  if (content == BvhContent::Resampled) {
    const base::ChannelMatrix reconstruction = extract::reconstruct(clip.motion, run.keys, run.interpolation);
    motion::write_bvh_file(path, clip.clip_with_channels(reconstruction));
  } else {
    motion::write_bvh_file(path, clip.clip_with_channels(clip.motion.channels), run.keys);
  }
}

const char* content_words(BvhContent content) {
  return content == BvhContent::Resampled ? "resampled: every frame reconstructed from the keys"
                                          : "key-frames only: BVH frame k is source frame keys[k]";
}

}  // namespace keyscope::analysis
