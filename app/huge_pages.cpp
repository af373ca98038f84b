#include "huge_pages.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace keyscope::cli {

namespace {
constexpr const char* kTunable = "glibc.malloc.hugetlb";
}

std::optional<std::string> huge_page_tunables(const HugePageInputs& inputs) {
#ifndef __GLIBC__
  (void)inputs;
  return std::nullopt;  // the tunable is glibc's
#else
  const std::string existing = inputs.tunables != nullptr ? inputs.tunables : "";
  if (existing.find(kTunable) != std::string::npos) return std::nullopt;  // set: started with it
  if (inputs.switch_value != nullptr && std::strcmp(inputs.switch_value, "0") == 0) return std::nullopt;
  if (inputs.preload != nullptr && std::strstr(inputs.preload, "vgpreload") != nullptr) return std::nullopt;
  if (inputs.thp_mode.find("[never]") != std::string::npos) return std::nullopt;
  // 1: madvise(MADV_HUGEPAGE) on what malloc maps, which the kernel's "madvise" mode honours.
  return existing.empty() ? std::string(kTunable) + "=1" : existing + ":" + kTunable + "=1";
#endif
}

std::string restart_executable() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error || self.empty() ? std::string("/proc/self/exe") : self.string();
}

void restart_with_huge_pages(char** argv) {
  HugePageInputs inputs;
  inputs.tunables = std::getenv("GLIBC_TUNABLES");
  inputs.switch_value = std::getenv("KEYSCOPE_HUGE_PAGES");
  inputs.preload = std::getenv("LD_PRELOAD");
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  inputs.thp_mode.assign(std::istreambuf_iterator<char>(mode), std::istreambuf_iterator<char>());
  const std::optional<std::string> tunables = huge_page_tunables(inputs);
  if (!tunables) return;
  if (setenv("GLIBC_TUNABLES", tunables->c_str(), 1) != 0) return;
  const std::string executable = restart_executable();
  execv(executable.c_str(), argv);
  // A binary replaced since it started (rebuilt, say) has no path: the running file itself.
  if (executable != "/proc/self/exe") execv("/proc/self/exe", argv);
  // The exec failed (no /proc, say): go on without huge pages, and never try again below.
  if (inputs.tunables != nullptr) {
    setenv("GLIBC_TUNABLES", inputs.tunables, 1);
  } else {
    unsetenv("GLIBC_TUNABLES");
  }
}

}  // namespace keyscope::cli
