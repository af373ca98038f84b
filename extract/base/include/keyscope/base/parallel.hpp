#pragma once
// Threads for the pipeline's independent pieces (per cluster, per pair, per frame), owned by the
// caller: the viewer keeps one for the weight changes it re-runs; a call without one runs on the
// calling thread alone.
//
// Determinism: a body handed to for_each gets a range of indices and must write only what
// belongs to those indices (one result per cluster, per pair, per frame), computed the same way
// whatever thread runs it; sums over indices are taken by the caller afterwards, in index order.
// So the answer is bit for bit the single-thread answer for any thread count and any timing.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace keyscope::base {

class WorkerPool {
 public:
  // `threads` counts the caller: threads - 1 workers are started (none for 1 or less). Each
  // worker calls `worker_start` first, if given, on its own thread (e.g. to lower its priority).
  explicit WorkerPool(int threads, std::function<void()> worker_start = nullptr);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }

  // body(begin, end) over [0, n) in chunks of about n / (4 * threads) indices (at least
  // `min_chunk`), claimed in turn by the caller and the workers; returns when all are done. The
  // caller takes chunks too, so a worker the scheduler has not woken yet delays nothing. Not
  // reentrant: one for_each at a time per pool (the body must not call for_each on it).
  void for_each(std::size_t n, std::size_t min_chunk, const std::function<void(std::size_t, std::size_t)>& body);

 private:
  void work();
  // Claims and runs chunks of the current job until none is left.
  void run_chunks();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  const std::function<void(std::size_t, std::size_t)>* body_ = nullptr;
  std::size_t n_ = 0;
  std::size_t chunk_ = 1;
  std::size_t next_ = 0;      // first index not yet claimed
  // Chunks claimed and not finished, and the job count: changed under mutex_ only, atomic so
  // that the caller and idle workers can poll them without it (see kSpin in parallel.cpp).
  std::atomic<std::size_t> running_{0};
  std::atomic<unsigned long> generation_{0};
  std::exception_ptr failure_;  // the first exception a chunk threw, rethrown by for_each
  std::atomic<bool> stopping_{false};
};

// for_each on `pool`, or on the calling thread when there is none (or it has one thread).
void for_each_block(WorkerPool* pool, std::size_t n, std::size_t min_chunk,
                    const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace keyscope::base
