#pragma once
// The methods beyond the paper as registry entries (methods.hpp): each takes the clip's
// rotation channels (the channels Eq. 7 sums over, docs/paper-readings.md §8) and the asked key
// count (key_count <= 0: the paper's floor(N/25) + 2, as the baselines take).

#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/cubic_cost.hpp"
#include "keyscope/extract/settings.hpp"

namespace keyscope::base {
class WorkerPool;
}

namespace keyscope::extract {

// "optimal": the exact minimum of Eq. 7's sum for the count (optimal.hpp).
base::KeySet optimal_method(const base::MotionData& motion, const Settings& settings, int key_count);
// The same with forced keys (optimal.hpp: the optimum among the key sets that hold `pinned`).
// `workers`: threads for its segment costs (optimal.hpp: the same keys for any count).
base::KeySet optimal_method(const base::MotionData& motion, const Settings& settings, int key_count,
                            const base::KeySet& pinned, base::WorkerPool* workers = nullptr);

// The optimum under the cubic reconstruction (`--method optimal --interp cubic`): the exact
// minimum, for the count, of the fitted cubic's weighted squared residual (cubic_cost.hpp) on
// the joints' quaternion components and position channels. key_count <= 0: the paper's count. `pinned`: forced keys, as for optimal_method.
base::KeySet optimal_cubic_keys(const base::MotionData& motion, const Settings& settings, int key_count,
                                const CubicWeights& weights = {}, const base::KeySet& pinned = {},
                                base::WorkerPool* workers = nullptr);
// "minimax": the smallest largest channel error for the count, greedy (max_error.hpp).
base::KeySet minimax_method(const base::MotionData& motion, const Settings& settings, int key_count);
// "simplify": curve simplification, Lim and Thalmann 2001 (simplify.hpp).
base::KeySet simplify_method(const base::MotionData& motion, const Settings& settings, int key_count);
// "kmeans": frames nearest k-means centres plus the end frames (kmeans.hpp).
base::KeySet kmeans_method(const base::MotionData& motion, const Settings& settings, int key_count);

}  // namespace keyscope::extract
