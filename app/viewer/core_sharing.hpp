#pragma once
// How a long clip's background runs share the cores with the UI. On a software GL driver
// (Mesa's llvmpipe, as under Xvfb or on a machine without a GPU) a frame's drawing is done by
// llvmpipe's rasterizer threads, one per core by default; a background run on every core makes
// them wait for a core at every draw, several times a frame, and on a VM the host also takes a
// virtual CPU away for milliseconds whenever all of them are busy (scripts/measure-cpu-stalls.sh).
// So a long clip's runs leave a core to the UI, and a viewer that starts on a long clip has
// llvmpipe rasterize on the drawing thread itself (LP_NUM_THREADS=0): the UI then needs one core
// and one thread, with no hand-over to a rasterizer thread that must be woken and scheduled for
// every draw (behind the run's thread, on a kernel without wake-up preemption, until the next
// 4 ms tick). Measured on the 100k-frame clip (2 cores, docs/performance.md, "A core for the UI"
// and "Whose are the slow frames"): runs with a frame past 16 ms, 4 of 11 with a rasterizer per
// core, 4 of 38 with one rasterizer thread, 1 of 30 on the drawing thread; frames over 10 ms,
// 17 with one rasterizer thread and 3 on the drawing thread in ten runs each, the UI's waits for
// a core over 1 ms 12-15 and 0-8 per run. A short clip keeps llvmpipe's default: its frames draw
// on every core, 2.5 ms against 3.8 on one.

namespace keyscope::viewer {

// The threads of a long clip's worker pool (the run's own thread among them): every core but
// one, at least one.
int background_pool_threads(unsigned cores);

// Whether a viewer starting on a clip of `frames` frames should have llvmpipe rasterize on the
// drawing thread: a long clip (`long_clip_frames` and up; 0: never), and no LP_NUM_THREADS of
// the user's (`user_setting`, null when unset; theirs is kept).
bool wants_rasterizing_on_drawing_thread(int frames, int long_clip_frames, const char* user_setting);

// Sets LP_NUM_THREADS=0 for the GL context about to be made when
// wants_rasterizing_on_drawing_thread says so (llvmpipe reads it once, when its first context is
// made; other drivers ignore it). True when it set it.
bool rasterize_on_drawing_thread_for(int frames, int long_clip_frames);

// How many threads of this process have a name that starts with `prefix` (Linux: their comm;
// llvmpipe names its rasterizers "llvmpipe-N"); -1 where the system cannot tell.
int threads_named(const char* prefix);

}  // namespace keyscope::viewer
