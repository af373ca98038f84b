#include "core_sharing.hpp"

#include <algorithm>
#include <cstdlib>

namespace keyscope::viewer {

int background_pool_threads(unsigned cores) { return std::max(1, static_cast<int>(cores) - 1); }

bool wants_one_rasterizer_thread(int frames, int long_clip_frames, const char* user_setting) {
  return user_setting == nullptr && long_clip_frames > 0 && frames >= long_clip_frames;
}

bool rasterize_on_one_thread_for(int frames, int long_clip_frames) {
  if (!wants_one_rasterizer_thread(frames, long_clip_frames, std::getenv("LP_NUM_THREADS"))) return false;
  return setenv("LP_NUM_THREADS", "1", 0) == 0;
}

}  // namespace keyscope::viewer
