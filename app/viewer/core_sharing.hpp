#pragma once
// How a long clip's background runs share the cores with the UI. On a software GL driver
// (Mesa's llvmpipe, as under Xvfb or on a machine without a GPU) a frame's drawing is done by
// llvmpipe's rasterizer threads, one per core by default; a background run on every core makes
// them wait for a core at every draw, several times a frame, and on a VM the host also takes a
// virtual CPU away for milliseconds whenever all of them are busy (scripts/measure-cpu-stalls.sh).
// So a long clip's runs leave a core to the UI, and a viewer that starts on a long clip has
// llvmpipe rasterize on one thread: the UI then needs one core (the drawing thread and its
// rasterizer take turns), the run has the others. Measured on the 100k-frame clip (2 cores,
// docs/performance.md, "A core for the UI"): the slowest frame passed 16 ms in 4 runs of 38,
// against 4 of 11 before, and the runs took no longer.

namespace keyscope::viewer {

// The threads of a long clip's worker pool (the run's own thread among them): every core but
// one, at least one.
int background_pool_threads(unsigned cores);

// Whether a viewer starting on a clip of `frames` frames should have llvmpipe rasterize on one
// thread: a long clip (`long_clip_frames` and up; 0: never), and no LP_NUM_THREADS of the user's
// (`user_setting`, null when unset; theirs is kept).
bool wants_one_rasterizer_thread(int frames, int long_clip_frames, const char* user_setting);

// Sets LP_NUM_THREADS=1 for the GL context about to be made when wants_one_rasterizer_thread
// says so (llvmpipe reads it once, when its first context is made; other drivers ignore it).
// True when it set it.
bool rasterize_on_one_thread_for(int frames, int long_clip_frames);

}  // namespace keyscope::viewer
