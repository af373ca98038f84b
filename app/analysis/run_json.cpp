#include "run_json.hpp"

#include <cmath>
#include <string>

#include "keyscope/extract/methods.hpp"
#include "keyscope/extract/words.hpp"

namespace keyscope::analysis {
namespace {

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json to_json(const LoadedClip& clip, const Run& run) {
  const extract::Settings& s = run.settings;
  nlohmann::json json;
  json["file"] = clip.skeleton.source_name;
  json["frames"] = clip.motion.frame_count();
  json["frame_time"] = clip.motion.frame_time;
  json["method"] = run.method;
  json["interpolation"] = std::string(extract::to_string(run.interpolation));
  // The reading behind the position errors (--position-channels).
  json["position_channels"] = std::string(motion::to_string(clip.skeleton.position_channels));
  json["keys"] = run.keys;
  json["key_count"] = run.keys.size();
  json["compression"] = clip.motion.frame_count() > 0
                            ? static_cast<double>(run.keys.size()) / clip.motion.frame_count()
                            : 0.0;
  json["time_ms"] = run.time_ms;
  // Pinned keys (`--pin`), only when there are some: without them the output is what it was.
  // "forced": the exact optimum or budget among the key sets that hold them (key_count is then
  // the asked count, or the budget's fewest); "added": the method's own keys with the pins added
  // (key_count may exceed key_count_asked).
  if (!run.pinned.empty()) {
    json["pinned"] = run.pinned;
    json["key_count_asked"] = run.key_count_asked > 0 ? nlohmann::json(run.key_count_asked) : nlohmann::json(nullptr);
    json["pin_mode"] = run.method == "budget" || extract::forces_pins(run.method) ? "forced" : "added";
  }
  json["error"] = {
      {"eq7", finite_or_null(run.eq7.eq7)},
      {"eq7_channels",
       "rotation channels (every joint's Euler angles made continuous in time, degrees; root translation excluded)"},
      {"eq7_sum_squared", run.eq7.sum_squared},
      {"position_mean", run.position.mean},
      {"position_max", run.position.max},
      {"position_mean_cm", run.position.mean_cm()},
      {"position_max_cm", run.position.max_cm()},
      {"unit", clip.unit_name},
      {"unit_cm", clip.units_to_cm},
      {"per_frame_eq7", run.eq7.per_frame},
      {"per_frame_position_mean", run.position.per_frame_mean},
  };
  json["settings"] = {
      {"weights", std::string(extract::to_string(s.weights))},
      {"angles", std::string(extract::to_string(s.angle_difference))},
      {"distance", std::string(extract::to_string(s.distance))},
      {"dispersion", std::string(extract::to_string(s.dispersion))},
      {"initial", std::string(extract::to_string(s.initial_classes))},
      {"clusters", std::string(extract::to_string(s.cluster_space))},
      {"rate_scaling", std::string(extract::to_string(s.rate_scaling))},
      {"thresholds", std::string(extract::to_string(s.threshold_update))},
      {"skip_leading_frames", s.skip_leading_frames},
      {"bridged_glitches", s.bridged_glitches.size()},
      {"pose_window_seconds", finite_or_null(s.pose_window_seconds)},  // null: +inf, every cluster
      {"max_merges", s.max_merges_per_iteration},
      {"iterations", s.max_iterations},
      {"band", s.enforce_count_band},
  };
  nlohmann::json glitches = nlohmann::json::array();
  for (const extract::Glitch& g : clip.glitches)
    glitches.push_back({{"frame", g.first_frame},
                        {"frames", g.frames},
                        {"joint", clip.motion.joints[static_cast<std::size_t>(g.joint)].name},
                        {"size_degrees", g.size_degrees}});
  json["glitches"] = glitches;
  const base::AngleContinuity filter = clip.skeleton.angle_filter.value_or(base::AngleContinuity{});
  json["continuous_angles"] = {{"filtered", clip.skeleton.angle_filter.has_value()},
                               {"wraps_removed", filter.wraps},
                               {"flips_removed", filter.flips},
                               {"values_changed", filter.changed_values}};
  if (!run.isodata) {
    json["clusters"] = nullptr;  // no clusters: a fixed-count method
    json["threshold"] = nullptr;
    return json;
  }
  const extract::ExtractionResult& r = *run.isodata;
  json["clusters"] = r.cluster;
  json["threshold"] = {{"T", r.threshold.T},
                       {"D_T", r.threshold.D_T},
                       {"pair_frame", r.threshold.pair_frame},
                       {"curve", r.threshold.curve}};
  json["count_source"] = std::string(extract::to_string(extract::count_source(r)));
  json["dif"] = r.dif;
  json["parameters"] = {{"K", r.K}, {"O_N", r.O_N}, {"O_s", r.O_s}, {"O_c", r.O_c}, {"L", r.L}, {"I", r.I}};
  json["joint_weights"] = r.joint_weights;
  json["initial_classes"] = {{"count", r.initial_class_count}, {"of_frame", r.initial_class}};
  nlohmann::json iterations = nlohmann::json::array();
  for (const extract::IterationRecord& it : r.iterations)
    iterations.push_back({{"iteration", it.iteration}, {"phase", std::string(extract::to_string(it.phase))},
                          {"count_before", it.count_before}, {"count_after", it.count_after},
                          {"splits", it.splits}, {"merges", it.merges}, {"O_s", it.O_s}, {"O_c", it.O_c}});
  json["iterations"] = iterations;
  json["reached_expected_count"] = r.reached_expected_count;
  nlohmann::json clusters = nlohmann::json::array();
  for (const extract::ClusterSummary& c : r.clusters)
    clusters.push_back({{"first", c.first_frame}, {"last", c.last_frame}, {"size", c.size},
                        {"key_frame", c.key_frame}, {"dispersion", c.dispersion}});
  json["cluster_summary"] = clusters;
  return json;
}

std::string json_text(const nlohmann::json& json) { return json.dump(1) + "\n"; }

}  // namespace keyscope::analysis
