#include "core_sharing.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

namespace keyscope::viewer {

int background_pool_threads(unsigned cores) { return std::max(1, static_cast<int>(cores) - 1); }

bool wants_rasterizing_on_drawing_thread(int frames, int long_clip_frames, const char* user_setting) {
  return user_setting == nullptr && long_clip_frames > 0 && frames >= long_clip_frames;
}

bool rasterize_on_drawing_thread_for(int frames, int long_clip_frames) {
  if (!wants_rasterizing_on_drawing_thread(frames, long_clip_frames, std::getenv("LP_NUM_THREADS"))) return false;
  return setenv("LP_NUM_THREADS", "0", 0) == 0;
}

int threads_named(const char* prefix) {
#ifdef __linux__
  std::error_code error;
  std::filesystem::directory_iterator task("/proc/self/task", error);
  if (error) return -1;
  const std::string_view wanted(prefix);
  int count = 0;
  // increment(error), not ++: the listing changes while threads come and go, and must not throw.
  for (; task != std::filesystem::directory_iterator(); task.increment(error)) {
    if (error) return -1;
    std::ifstream comm(task->path() / "comm");  // a thread that has just ended: no name, not counted
    std::string name;
    if (std::getline(comm, name) && name.compare(0, wanted.size(), wanted) == 0) ++count;
  }
  return error ? -1 : count;
#else
  (void)prefix;
  return -1;
#endif
}

}  // namespace keyscope::viewer
