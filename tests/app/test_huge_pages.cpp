// The restart with huge pages (app/huge_pages.hpp): when keyscope starts itself again with
// glibc.malloc.hugetlb=1, and that it does so exactly once, on the built binary; and the results
// are the same with and without it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_run.hpp"
#include "huge_pages.hpp"

namespace {

using keyscope::cli::huge_page_tunables;
using keyscope::cli::HugePageInputs;
using keyscope::test::cmu;
using keyscope::test::CliRun;

HugePageInputs inputs(const char* tunables, const char* switch_value = nullptr, const char* preload = nullptr,
                      std::string thp = "always [madvise] never\n") {
  HugePageInputs in;
  in.tunables = tunables;
  in.switch_value = switch_value;
  in.preload = preload;
  in.thp_mode = std::move(thp);
  return in;
}

TEST(HugePages, TheTunableIsAddedOnceAndOnlyWhereItHelps) {
  EXPECT_EQ(huge_page_tunables(inputs(nullptr)), "glibc.malloc.hugetlb=1");
  EXPECT_EQ(huge_page_tunables(inputs("")), "glibc.malloc.hugetlb=1");
  // The user's own tunables are kept.
  EXPECT_EQ(huge_page_tunables(inputs("glibc.malloc.check=3")), "glibc.malloc.check=3:glibc.malloc.hugetlb=1");
  // Set already (the restarted process, or the user's choice, 0 included): no restart.
  EXPECT_FALSE(huge_page_tunables(inputs("glibc.malloc.hugetlb=1")));
  EXPECT_FALSE(huge_page_tunables(inputs("glibc.malloc.check=3:glibc.malloc.hugetlb=0")));
  // Switched off, under valgrind (a restart would leave the tool), or no huge pages to be had.
  EXPECT_FALSE(huge_page_tunables(inputs(nullptr, "0")));
  EXPECT_TRUE(huge_page_tunables(inputs(nullptr, "1")));
  EXPECT_FALSE(huge_page_tunables(inputs(nullptr, nullptr, "/usr/libexec/valgrind/vgpreload_memcheck-amd64-linux.so")));
  EXPECT_TRUE(huge_page_tunables(inputs(nullptr, nullptr, "/usr/lib/libsomething.so")));
  EXPECT_FALSE(huge_page_tunables(inputs(nullptr, nullptr, nullptr, "always madvise [never]\n")));
  EXPECT_TRUE(huge_page_tunables(inputs(nullptr, nullptr, nullptr, "[always] madvise never\n")));
  EXPECT_TRUE(huge_page_tunables(inputs(nullptr, nullptr, nullptr, "")));  // unknown: try
}

// The restart executes the binary by its own path, so that the process keeps the binary's name
// (the kernel names it after the file executed: "exe" after /proc/self/exe).
TEST(HugePages, TheRestartKeepsTheProgramsName) {
#ifndef __linux__
  GTEST_SKIP() << "/proc/self/exe is Linux's";
#else
  const std::filesystem::path executable = keyscope::cli::restart_executable();
  EXPECT_TRUE(executable.is_absolute()) << executable;
  EXPECT_NE(executable, "/proc/self/exe");
  EXPECT_TRUE(std::filesystem::equivalent(executable, "/proc/self/exe")) << executable;
  std::ifstream comm("/proc/self/comm");
  std::string name;
  std::getline(comm, name);
  EXPECT_EQ(executable.filename().string().substr(0, 15), name);  // this test binary's own name
#endif
}

// How many times the dynamic loader started the program (LD_DEBUG=libs names each start).
int program_starts(const std::string& environment, const std::string& args) {
  const CliRun run =
      keyscope::test::run_shell(environment + " LD_DEBUG=libs " + keyscope::test::keyscope_command(args) + " 2>&1 >/dev/null");
  EXPECT_EQ(run.code, 0) << run.out;
  int starts = 0;
  for (std::size_t at = run.out.find("transferring control:"); at != std::string::npos;
       at = run.out.find("transferring control:", at + 1))
    ++starts;
  return starts;
}

std::string thp_mode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(HugePages, TheBinaryStartsAgainOnceWithTheTunable) {
  if (thp_mode().find("[never]") != std::string::npos) GTEST_SKIP() << "the kernel gives no transparent huge pages here";
  // env -u: the test's own environment may carry the tunable (a run under the restarted keyscope).
  EXPECT_EQ(program_starts("env -u GLIBC_TUNABLES -u KEYSCOPE_HUGE_PAGES", "--version"), 2);
  EXPECT_EQ(program_starts("env -u GLIBC_TUNABLES KEYSCOPE_HUGE_PAGES=0", "--version"), 1);
  EXPECT_EQ(program_starts("env GLIBC_TUNABLES=glibc.malloc.hugetlb=1", "--version"), 1);
}

std::string without_time(std::string json) {
  const std::size_t at = json.find("\"time_ms\"");
  if (at == std::string::npos) return json;
  const std::size_t end = json.find_first_of(",}", at);
  return json.erase(at, end - at);
}

TEST(HugePages, TheResultsAreTheSameWithAndWithout) {
  for (const std::string& args : {std::string("--method optimal --interp cubic"), std::string("")}) {
    const CliRun with = keyscope::test::run_shell("env -u GLIBC_TUNABLES -u KEYSCOPE_HUGE_PAGES " +
                                                  keyscope::test::keyscope_command("extract " + cmu("01_01.bvh") + " " + args + " --json -"));
    const CliRun without = keyscope::test::run_shell(
        "env -u GLIBC_TUNABLES KEYSCOPE_HUGE_PAGES=0 " + keyscope::test::keyscope_command("extract " + cmu("01_01.bvh") + " " + args + " --json -"));
    ASSERT_EQ(with.code, 0);
    ASSERT_EQ(without.code, 0);
    ASSERT_NE(with.out.find("\"keys\""), std::string::npos);
    EXPECT_EQ(without_time(with.out), without_time(without.out)) << args;
  }
}

}  // namespace
