#pragma once
// The real ClipLoader and Extractor of the viewer: keyscope::motion's BVH reader and forward
// kinematics, keyscope::extract's methods, reconstruction and error measures.

#include "cli_common.hpp"
#include "viewer_state.hpp"

namespace keyscope::viewer {

// Reads a BVH file with the commands' default motion options (cli::MotionOptions{}), caches FK
// of every frame, keeps the reader's warnings. A file that does not read gives the reader's
// message (file, line, column, what was expected).
LoadResult load_clip_file(const std::string& path);
// load_clip_file with the commands' motion options applied to every clip it reads (`keyscope
// view` and `render` pass theirs: --position-channels).
ClipLoader clip_file_loader(const cli::MotionOptions& options);

// Every method of the extraction library, and the weight presets.
Extractor library_extractor();

// Whether a joint name is a finger or a thumb (CMU: LeftFingerBase, LThumb, LeftHandIndex1...).
bool is_finger_or_thumb(const std::string& joint_name);

}  // namespace keyscope::viewer
