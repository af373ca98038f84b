// Step 3 (§3): the initial classes, by the adjacent cut or the centre scan (isodata_detail.hpp).
#include <algorithm>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "isodata_detail.hpp"

namespace keyscope::extract::detail {
namespace {

// Step 3's centre scan (§3): a frame starts a class when its distance to the running mean of the
// current class (time-unwrapped features, see FrameDistance, so a class across a +-180 crossing
// keeps its centre between its frames) is >= D_T and > 0.
struct ScanState {
  Eigen::VectorXd sum;
  Eigen::VectorXd centre;
  int members = 0;
};

// A class starting at `frame`: sum x, one member, centre x / 1 (= x, bit for bit).
ScanState class_at(const FrameDistance& distance, int frame) {
  ScanState state;
  state.sum = Eigen::Map<const Eigen::VectorXd>(distance.row(frame), distance.dimension());
  state.members = 1;
  state.centre = state.sum / static_cast<double>(state.members);
  return state;
}

// The scan over frames [begin, end) from `state`, each frame's start (1) or not (0) written to
// `starts`. With `stop_on_agreement`, `starts` holds on entry a scan of these frames from a
// guessed state, and the scan stops at the first frame where both start a class: the state after
// a start is the same whatever came before, so from there on the guess is the scan. Returns that
// frame, or `end`.
int centre_scan(const FrameDistance& distance, double D_T, int begin, int end, ScanState& state,
                std::vector<char>& starts, bool stop_on_agreement) {
  const int dims = distance.dimension();
  for (int f = begin; f < end; ++f) {
    const Eigen::Map<const Eigen::VectorXd> x(distance.row(f), dims);
    const double d = dims > 0 ? distance(x.data(), state.centre.data()) : 0.0;
    const bool start = d >= D_T && d > 0.0;
    if (start) {
      state.sum = x;
      state.members = 1;
    } else {
      state.sum += x;
      ++state.members;
    }
    state.centre = state.sum / static_cast<double>(state.members);
    const bool guessed = starts[static_cast<std::size_t>(f)] != 0;
    starts[static_cast<std::size_t>(f)] = start ? 1 : 0;
    if (stop_on_agreement && start && guessed) return f;
  }
  return end;
}

}  // namespace

// Which frames start a class (frame 0 always). The scan is sequential, but a class start resets
// it: with workers, the frames are cut into one block per thread and each block after the first
// is scanned at once from the guess "a class starts at its first frame". The true scan then
// runs on from each block's start only until it and the guess start a class at the same frame
// (usually within a class or two); the guess is the true scan from there. On one thread: the
// plain scan. The same starts either way, bit for bit the same arithmetic.
std::vector<char> centre_scan_starts(const FrameDistance& distance, double D_T, base::WorkerPool* workers) {
  const int n = static_cast<int>(distance.features().rows());
  std::vector<char> starts(static_cast<std::size_t>(n), 0);
  if (n == 0) return starts;
  const int threads = workers != nullptr ? workers->threads() : 1;
  const int blocks = std::clamp(n / 1024, 1, threads);  // short clips: not worth a hand-over
  std::vector<int> block_first(static_cast<std::size_t>(blocks) + 1);
  for (int b = 0; b <= blocks; ++b)
    block_first[static_cast<std::size_t>(b)] = static_cast<int>(static_cast<long long>(n) * b / blocks);
  std::vector<ScanState> block_end(static_cast<std::size_t>(blocks));
  base::for_each_block(workers, static_cast<std::size_t>(blocks), 1, [&](std::size_t first, std::size_t last) {
    for (std::size_t b = first; b < last; ++b) {
      const int begin = block_first[b];
      ScanState state = class_at(distance, begin);
      starts[static_cast<std::size_t>(begin)] = 1;
      centre_scan(distance, D_T, begin + 1, block_first[b + 1], state, starts, false);
      block_end[b] = std::move(state);
    }
  });
  ScanState state = std::move(block_end[0]);  // block 0 started from the true state
  for (int b = 1; b < blocks; ++b) {
    const int end = block_first[static_cast<std::size_t>(b) + 1];
    if (centre_scan(distance, D_T, block_first[static_cast<std::size_t>(b)], end, state, starts, true) < end)
      state = std::move(block_end[static_cast<std::size_t>(b)]);  // agreed: the guess's end is the truth
  }
  return starts;
}

std::vector<int> initial_classes(const FrameDistance& distance, const std::vector<double>& dif, double D_T,
                                 InitialClasses rule, base::WorkerPool* workers) {
  const int n = static_cast<int>(distance.features().rows());
  std::vector<int> classes(static_cast<std::size_t>(n), 0);
  int label = 0;
  if (rule == InitialClasses::AdjacentCut) {
    for (int f = 1; f < n; ++f) {
      const double d = dif[static_cast<std::size_t>(f - 1)];
      if (d >= D_T && d > 0.0) ++label;
      classes[static_cast<std::size_t>(f)] = label;
    }
  } else {
    const std::vector<char> starts = centre_scan_starts(distance, D_T, workers);
    for (int f = 1; f < n; ++f) {
      if (starts[static_cast<std::size_t>(f)] != 0) ++label;
      classes[static_cast<std::size_t>(f)] = label;
    }
  }
  return classes;
}

}  // namespace keyscope::extract::detail
