#include "method_comparison.hpp"

#include <exception>

#include "keyscope/extract/methods.hpp"
#include "library_bridge.hpp"

namespace keyscope::viewer {

// Every registry method at one count, measured as `keyscope compare` measures, and each one's
// total squared error over the optimum's.
std::vector<MethodComparison> compare_methods_at(const LoadedClip& clip, const ExtractionRequest& request, int key_count) {
  analysis::Request base = analysis_request(clip, request);
  base.max_error.reset();
  base.keys = key_count;
  std::vector<MethodComparison> rows;
  double optimal = 0.0;
  for (const extract::KeyMethod& method : extract::key_methods()) {
    MethodComparison row;
    row.method = std::string(method.name);
    try {
      base.method = row.method;
      const analysis::Run run = analysis::run(clip, base, nullptr, {.use_clip_workers = true});
      row.keys = static_cast<int>(run.keys.size());
      row.eq7 = run.eq7.eq7;
      row.sum_squared = run.eq7.sum_squared;
      row.position_mean_cm = run.position.mean_cm();
      row.position_max_cm = run.position.max_cm();
      row.time_ms = run.time_ms;
      if (row.method == "optimal") optimal = row.sum_squared;
    } catch (const std::exception& e) {
      row.error = e.what();
    }
    rows.push_back(std::move(row));
  }
  for (MethodComparison& row : rows)
    if (row.error.empty())
      row.ratio_to_optimal = optimal > 0.0 ? row.sum_squared / optimal : (row.sum_squared == 0.0 ? 1.0 : 0.0);
  return rows;
}

}  // namespace keyscope::viewer
