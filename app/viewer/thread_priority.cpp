#include "thread_priority.hpp"

#include <algorithm>
#include <cerrno>

#ifdef __linux__
#include <pthread.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace keyscope::viewer {

#ifdef __linux__
namespace {
// Linux keeps a nice value per thread (task): PRIO_PROCESS with a thread id addresses that one
// thread alone (setpriority(2), "BUGS": not POSIX's per-process reading).
id_t this_thread_id() { return static_cast<id_t>(syscall(SYS_gettid)); }
}  // namespace

int this_thread_nice() {
  errno = 0;
  const int nice = getpriority(PRIO_PROCESS, this_thread_id());
  return errno == 0 ? nice : 0;
}

bool lower_this_thread_priority() {
  const int target = std::min(19, this_thread_nice() + kBackgroundNiceIncrement);
  return setpriority(PRIO_PROCESS, this_thread_id(), target) == 0;
}

bool name_this_thread(const char* name) { return pthread_setname_np(pthread_self(), name) == 0; }
#else
int this_thread_nice() { return 0; }
bool lower_this_thread_priority() { return false; }
bool name_this_thread(const char*) { return false; }
#endif

}  // namespace keyscope::viewer
