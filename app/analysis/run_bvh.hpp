#pragma once
// A run's key-frames as a BVH, the way `keyscope reduce` and the viewer's export write it. BVH has
// no curves, so it holds either the key-frames alone (BVH frame k is source frame keys[k]; the
// frame numbers go in a JSON file beside it) or, resampled, every frame of the reconstruction
// from the keys under the run's interpolation.

#include <filesystem>
#include <string>

#include "analysis/loaded_clip.hpp"
#include "analysis/run.hpp"

namespace keyscope::analysis {

enum class BvhContent {
  KeyFramesOnly,  // the source rows at the keys
  Resampled,      // every frame, reconstructed from the keys (extract::reconstruct)
};

// OUT.bvh -> OUT.keys.json (any other name: NAME.keys.json): where the frame numbers go.
std::string keys_json_path(const std::string& bvh_path);

// Writes the BVH through motion::write_bvh_file (atomically: the old file or the whole new one).
// Throws io::FileWriteError.
void write_run_bvh(const std::filesystem::path& path, const LoadedClip& clip, const Run& run, BvhContent content);

// What the BVH holds, in words, for the JSON beside it ("content").
const char* content_words(BvhContent content);

}  // namespace keyscope::analysis
