#pragma once
// "Export keys": the viewer's current key set (the edited one, pins and hand edits included) in
// the format the path's extension names, each written atomically (the old file or the whole new
// one, never half a file):
// - .gltf / .glb: the glTF 2.0 animation `keyscope export` writes, with the viewer's
//   interpolation (slerp: sampler LINEAR, cubic: CUBICSPLINE; Euler-linear has no glTF sampler
//   and is refused with a message naming the two that work) and the clip's units guess;
// - .bvh: the BVH `keyscope reduce` writes, the key-frames alone or (resample) every frame of the
//   reconstruction, with OUT.keys.json beside it holding the frame numbers and the edits;
// - anything else: the key-frames as `keyscope extract --json` writes them (ViewerState::export_json).

#include <string>

#include "viewer/viewer_state.hpp"

namespace keyscope::viewer {

enum class ExportFormat { Json, Gltf, Bvh };

// By the path's extension, in any case.
ExportFormat export_format(const std::string& path);

// Writes the state's keys to `path`; `resample_bvh` picks a resampled BVH over the key-frames
// alone (only .bvh looks at it). Returns the status line to show. Throws std::runtime_error with
// a message to show (no key-frames, a refused interpolation, a file that cannot be written). Each
// file is whole or untouched; a .bvh's frame numbers are written before it, so a BVH of
// key-frames alone is never left without them.
std::string export_keys(const ViewerState& state, const std::string& path, bool resample_bvh);

}  // namespace keyscope::viewer
