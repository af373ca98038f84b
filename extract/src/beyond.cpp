#include "keyscope/extract/beyond.hpp"

#include "keyscope/extract/chord_cost.hpp"
#include "keyscope/extract/kmeans.hpp"
#include "keyscope/extract/max_error.hpp"
#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/optimal.hpp"
#include "keyscope/extract/simplify.hpp"

namespace keyscope::extract {

base::KeySet optimal_method(const base::MotionData& motion, const Settings& settings, int key_count) {
  const ChordCost cost(motion.channels, motion.rotation_columns());
  return optimal_keys(cost, default_key_count(motion, settings, key_count)).keys;
}

base::KeySet optimal_method(const base::MotionData& motion, const Settings& settings, int key_count,
                            const base::KeySet& pinned, base::WorkerPool* workers) {
  const ChordCost cost(motion.channels, motion.rotation_columns());
  OptimalOptions options;
  options.pinned = pinned;
  options.workers = workers;
  return optimal_keys(cost, default_key_count(motion, settings, key_count), options).keys;
}

base::KeySet optimal_cubic_keys(const base::MotionData& motion, const Settings& settings, int key_count,
                                const CubicWeights& weights, const base::KeySet& pinned, base::WorkerPool* workers) {
  const CubicCost cost(cubic_cost_values(motion, weights, workers));
  OptimalOptions options;
  options.pinned = pinned;
  options.workers = workers;
  return optimal_keys(cost, default_key_count(motion, settings, key_count), options).keys;
}

base::KeySet minimax_method(const base::MotionData& motion, const Settings& settings, int key_count) {
  const ChordCost cost(motion.channels, motion.rotation_columns());
  return minimax_keys(channel_max_error(cost), motion.frame_count(),
                      default_key_count(motion, settings, key_count))
      .keys;
}

base::KeySet simplify_method(const base::MotionData& motion, const Settings& settings, int key_count) {
  const ChordCost cost(motion.channels, motion.rotation_columns());
  return simplify_keys(cost, {default_key_count(motion, settings, key_count), 0.0});
}

base::KeySet kmeans_method(const base::MotionData& motion, const Settings& settings, int key_count) {
  const ChordCost cost(motion.channels, motion.rotation_columns());
  return kmeans_keys(cost, {default_key_count(motion, settings, key_count), 50});
}

}  // namespace keyscope::extract
