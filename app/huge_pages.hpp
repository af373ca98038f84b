#pragma once
// Transparent huge pages for the heap. A long clip's analysis allocates hundreds of MB that are
// written once (channels, positions, the costs' tables); on 4 KiB pages every first touch is a page
// fault, a third of a whole `extract` on a 3,000-frame clip here. glibc's malloc asks the kernel
// for huge pages (madvise) when its tunable glibc.malloc.hugetlb=1 is set, but it reads tunables
// only when a process starts: so keyscope starts itself again, once, with it set. The results are
// the same either way; KEYSCOPE_HUGE_PAGES=0 turns it off.

#include <optional>
#include <string>

namespace keyscope::cli {

// What decides the restart, as read from the environment and the kernel.
struct HugePageInputs {
  const char* tunables = nullptr;   // GLIBC_TUNABLES
  const char* switch_value = nullptr;  // KEYSCOPE_HUGE_PAGES ("0": off)
  const char* preload = nullptr;    // LD_PRELOAD (valgrind's preload: stay under the tool)
  std::string thp_mode;             // /sys/kernel/mm/transparent_hugepage/enabled, "" if unknown
};

// The GLIBC_TUNABLES value to start again with, or nothing: when the tunable is already set (so
// the restarted process never restarts), when it is switched off, under valgrind, or when the
// kernel gives no huge pages ("[never]").
std::optional<std::string> huge_page_tunables(const HugePageInputs& inputs);

// The file the restart executes: the running binary's own path (Linux names a process after the
// file it executes, and "exe", after /proc/self/exe, is what top, ps and perf would show), or
// /proc/self/exe where that path cannot be read.
std::string restart_executable();

// Reads the inputs and, when huge_page_tunables says so, replaces the process with the same
// executable and arguments under the new GLIBC_TUNABLES. Returns only when it does not (or when
// the exec fails, and then the process goes on as it is).
void restart_with_huge_pages(char** argv);

}  // namespace keyscope::cli
