#pragma once
// The viewer's method table (the Methods panel's "Compare"): every method of the library at one
// key count on the clip, run by the analysis core as `keyscope compare` runs them.

#include <vector>

#include "analysis/loaded_clip.hpp"
#include "viewer_state.hpp"

namespace keyscope::viewer {

// One row per registry method, in the registry's order; a method that refuses the clip gets its
// message in the row. ratio_to_optimal is each total squared error over the optimum's.
std::vector<MethodComparison> compare_methods_at(const LoadedClip& clip, const ExtractionRequest& request,
                                                 int key_count);

}  // namespace keyscope::viewer
