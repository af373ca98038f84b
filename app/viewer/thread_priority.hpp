#pragma once
// Background work below the UI: a long clip's runs (RunScheduling::background_priority) and its
// worker pool's threads take a lower priority, so that on a busy machine the UI thread and the
// GL driver's threads (llvmpipe's rasterizers) come first and every frame keeps its 16 ms.
// Measured on the 100k-frame clip (2 cores, llvmpipe, docs/performance.md): with another build
// running, frames while a run went took 7.2-7.5 ms on average and up to 19-27 ms at the normal
// priority, 5.0-5.2 ms and at most 13.5-14.4 ms at nice +5, the runs taking 2.5-4x as long; on
// the idle machine 4.8-4.9 against 4.3-4.4 ms on average. Higher values (10, 19) starved the
// runs under that load (seconds per run) and gained little more when idle.
// An unprivileged thread may lower its priority but not raise it back: a run that must go at
// the normal priority again gets a new thread (RunThread).

namespace keyscope::viewer {

// How far a background thread's nice value is raised (Linux: per thread, 0..19).
constexpr int kBackgroundNiceIncrement = 5;

// Lowers the calling thread's priority by kBackgroundNiceIncrement (its nice value, capped at
// 19). False where the system has no per-thread priority or refused the change.
bool lower_this_thread_priority();

// The calling thread's nice value (0 where the system has none).
int this_thread_nice();

// Names the calling thread (Linux: its comm, at most 15 characters), as top -H, gdb and perf show
// it: "keyscope-run" for the runs' thread, "keyscope-pool" for a clip's worker pool. False where
// the system has no thread names or refused.
bool name_this_thread(const char* name);

}  // namespace keyscope::viewer
