#include "run_view.hpp"

#include <utility>

namespace keyscope::viewer {

ExtractionView view_of(const LoadedClip& clip, std::shared_ptr<const analysis::Run> run) {
  ExtractionView view;
  view.method = run->method;
  view.keys = run->keys;
  if (run->isodata) {
    const extract::ExtractionResult& result = *run->isodata;
    view.cluster_of_frame = result.cluster;
    for (const auto& c : result.clusters)
      view.clusters.push_back({c.first_frame, c.last_frame, c.size, c.key_frame, c.dispersion});
    view.dispersion_curve = result.threshold.curve;
    view.threshold_T = result.threshold.T;
    view.threshold_D_T = result.threshold.D_T;
  }
  view.eq7 = run->eq7.eq7;
  view.position_mean_cm = run->position.mean_cm();
  view.position_max_cm = run->position.max_cm();
  view.frame_error_cm = run->position.per_frame_mean;
  for (double& e : view.frame_error_cm) e *= clip.units_to_cm;
  view.time_ms = run->time_ms;
  view.follow_up_ms = run->follow_up_ms;
  view.run = std::move(run);
  return view;
}

}  // namespace keyscope::viewer
