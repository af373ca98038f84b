#pragma once
// The real ClipLoader and Extractor of the viewer: the analysis core's read_clip and run (the
// code of `keyscope extract`), with the viewer's request turned into the core's.

#include "analysis/loaded_clip.hpp"
#include "viewer_state.hpp"
#include "weight_presets.hpp"

namespace keyscope::viewer {

// Reads BVH files with this reading (`keyscope view --position-channels ...`); a file that does not
// read gives the reader's message (file, line, column, what was expected). Each clip gets threads
// of its own for the weight changes a person waits for.
// A clip of `background_from_frames` frames or more gets a worker pool of every core but one
// (core_sharing.hpp) whose threads run at the lowered priority of thread_priority.hpp
// (RunScheduling::background_priority; 0: never).
ClipLoader clip_file_loader(const analysis::MotionReading& reading = {}, int background_from_frames = 0);
// clip_file_loader()'s loader: the commands' default reading.
LoadResult load_clip_file(const std::string& path);

// Every method of the extraction library, and the weight presets.
Extractor library_extractor();

// The analysis request of the viewer's request on a clip (what `keyscope extract` would be given).
analysis::Request analysis_request(const LoadedClip& clip, const ExtractionRequest& request);

}  // namespace keyscope::viewer
