#pragma once
// What the viewer's panels show of an analysis run: the keys, ISODATA's clusters and threshold
// curve, Eq. 7, the position errors per frame in cm and the timings, with the run itself kept
// for the reconstruction and the export.

#include <memory>

#include "analysis/loaded_clip.hpp"
#include "analysis/run.hpp"
#include "viewer_state.hpp"

namespace keyscope::viewer {

ExtractionView view_of(const LoadedClip& clip, std::shared_ptr<const analysis::Run> run);

}  // namespace keyscope::viewer
