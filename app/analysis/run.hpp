#pragma once
// One analysis run on a loaded clip: the keys of a method (or of an error budget), ISODATA's
// details, Eq. 7, the world joint position error and the reconstruction. `keyscope extract`,
// `compare`, `table`, `batch`, `reduce` and the viewer all run this, so their numbers are one.

#include <atomic>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "keyscope/extract/distance.hpp"
#include "keyscope/extract/error.hpp"
#include "keyscope/extract/isodata.hpp"
#include "loaded_clip.hpp"
#include "request.hpp"

namespace keyscope::analysis {

struct Run {
  std::string method;  // the request's method, or "budget"
  base::KeySet keys;
  // The request's pins, sorted and unique (empty without), and the count the method was asked
  // for before they were added (0: the method chose its count, ISODATA and the budget).
  base::KeySet pinned;
  int key_count_asked = 0;
  double time_ms = 0.0;  // the key selection alone
  std::optional<extract::ExtractionResult> isodata;  // the pipeline's full result (isodata only)
  extract::ChannelError eq7;                         // Eq. 7 over the rotation channels
  extract::PositionError position;                   // world joint positions, clip units
  // What the run was made with: the settings completed for the clip, the reconstruction.
  extract::Settings settings;
  extract::Interpolation interpolation = extract::Interpolation::Linear;
  // World positions of the reconstruction (kept with RunOptions::keep_reconstruction).
  motion::PositionMatrix reconstruction;
  double follow_up_ms = 0.0;  // reconstruction, its forward kinematics and the errors
  // Eq. 1's weight-independent features this run used: a later run that differs only in the
  // weights (the viewer's slider) takes them instead of a pass over the channels.
  std::shared_ptr<const extract::FrameFeatures> features;
};

struct RunOptions {
  // The clip's threads for the run (the viewer's weight change a person waits for). Off for the
  // commands, which run clips or methods side by side. The numbers are the same either way.
  bool use_clip_workers = false;
  bool keep_reconstruction = false;
  // A run in the background (the viewer's, on a long clip): read between the run's stages; once
  // set, run() and measure() stop there by throwing RunCancelled.
  const std::atomic<bool>* cancelled = nullptr;
  // Raised at each stage to the share of the run done so far, 0 to 1 (the viewer's progress).
  std::atomic<double>* progress = nullptr;
};

// What run() and measure() throw when RunOptions::cancelled was set during the run.
class RunCancelled : public std::runtime_error {
 public:
  RunCancelled() : std::runtime_error("run cancelled") {}
};

// Runs the request on the clip (with its pins: Request::pinned). `previous` (a run on the same clip, or null) lends what does not
// change: the features when only the weights moved, and the reconstruction of every segment
// whose two keys stay neighbours (same interpolation), so a weight change that moves a few keys
// recomputes a few segments. The result is bit for bit that of a run without `previous`.
// Throws InputError: unknown method, invalid settings, a method that refuses the clip.
Run run(const LoadedClip& clip, const Request& request, const Run* previous = nullptr, const RunOptions& options = {});

// The measurement of given keys (Eq. 7, position error; the reconstruction when asked), as
// run() ends with it, for keys chosen elsewhere.
Run measure(const LoadedClip& clip, const Request& request, std::string method, base::KeySet keys, double time_ms,
            const Run* previous = nullptr, const RunOptions& options = {});

// The budget's keys: the fewest (exact breadth-first search, max_error.hpp) so that the largest
// joint position error (Position) or the largest rotation channel error (Channel) of the chord
// reconstruction stays within the tolerance (among the sets that hold the request's pins); then, while the clip's own reconstruction still
// exceeds it somewhere, a key at the worst frame of each such segment. The result meets the
// tolerance by the measure run() reports.
base::KeySet budget_keys(const LoadedClip& clip, const Request& request, const Tolerance& tolerance);

// The world positions of the reconstruction `rebuilt` of the clip from `keys`: linear, the keys'
// rows copied and every segment by motion::linear_reconstruction_positions (no sincos per
// frame); slerp, forward kinematics of `rebuilt`. With `previous`, the segments it already holds
// are copied from it.
motion::PositionMatrix reconstruction_positions(const LoadedClip& clip, const base::KeySet& keys,
                                                const base::ChannelMatrix& rebuilt,
                                                extract::Interpolation interpolation, const Run* previous = nullptr,
                                                base::WorkerPool* workers = nullptr);

}  // namespace keyscope::analysis
