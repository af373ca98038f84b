#include "keyscope/base/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <exception>

namespace keyscope::base {
namespace {

// How long an idle worker, and the caller waiting for the last chunks, poll before they sleep
// on the condition variable. A weight change of the viewer is some fifteen for_each calls a few
// hundred microseconds apart; a worker that went to sleep after each one was woken (futex, then
// the scheduler) tens of microseconds late every time, by when the caller had claimed most of
// the chunks itself (2 threads gave 1.2x). Polling with yield gives the core away whenever
// anything else wants it, and stops after this long.
constexpr std::chrono::microseconds kSpin{300};

template <typename Ready>
bool poll_for(Ready&& ready) {
  const auto until = std::chrono::steady_clock::now() + kSpin;
  for (int round = 0;; ++round) {
    if (ready()) return true;
    if ((round & 15) == 15 && std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::yield();
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads, std::function<void()> worker_start) {
  for (int t = 1; t < threads; ++t)
    workers_.emplace_back([this, worker_start] {
      if (worker_start) worker_start();
      work();
    });
}

WorkerPool::~WorkerPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& worker : workers_) worker.join();
}

void WorkerPool::work() {
  unsigned long seen = 0;
  for (;;) {
    poll_for([&] { return stopping_.load() || generation_.load() != seen; });
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    run_chunks();
  }
}

void WorkerPool::run_chunks() {
  for (;;) {
    const std::function<void(std::size_t, std::size_t)>* body = nullptr;
    std::size_t begin = 0;
    std::size_t end = 0;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (next_ >= n_) return;
      body = body_;
      begin = next_;
      end = std::min(n_, begin + chunk_);
      next_ = end;
      ++running_;
    }
    std::exception_ptr failure;
    try {
      (*body)(begin, end);
    } catch (...) {
      failure = std::current_exception();
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    if (failure && !failure_) failure_ = failure;
    if (--running_ == 0 && next_ >= n_) done_.notify_all();
  }
}

void WorkerPool::for_each(std::size_t n, std::size_t min_chunk,
                          const std::function<void(std::size_t, std::size_t)>& body) {
  if (n == 0) return;
  const std::size_t parts = 4 * static_cast<std::size_t>(threads());
  const std::size_t chunk = std::max<std::size_t>({min_chunk, 1, (n + parts - 1) / parts});
  if (workers_.empty() || chunk >= n) {
    body(0, n);
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    body_ = &body;
    n_ = n;
    chunk_ = chunk;
    next_ = 0;
    running_ = 0;
    failure_ = nullptr;
    ++generation_;
  }
  wake_.notify_all();
  run_chunks();
  poll_for([&] { return running_.load() == 0; });  // every chunk is claimed: the last ones finish
  std::exception_ptr failure;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return next_ >= n_ && running_ == 0; });
    body_ = nullptr;
    n_ = 0;
    next_ = 0;
    failure = failure_;
    failure_ = nullptr;
  }
  if (failure) std::rethrow_exception(failure);
}

void for_each_block(WorkerPool* pool, std::size_t n, std::size_t min_chunk,
                    const std::function<void(std::size_t, std::size_t)>& body) {
  if (pool != nullptr) {
    pool->for_each(n, min_chunk, body);
  } else if (n > 0) {
    body(0, n);
  }
}

}  // namespace keyscope::base
