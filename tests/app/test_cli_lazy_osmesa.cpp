// libOSMesa (and the libLLVM it brings, tens of ms of start-up) is loaded only when something is
// drawn offscreen: the built keyscope under LD_DEBUG=libs, which names every library the dynamic
// loader maps. Commands that draw nothing never map either; `keyscope render` maps both and
// writes its picture.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.hpp"

namespace {

using keyscope::test::cmu;
using keyscope::test::CliRun;

// Runs keyscope with `args` under LD_DEBUG=libs: `out` is the loader's trace (and the command's
// stderr), the command's stdout is dropped.
CliRun run_traced(const std::string& args) {
  return keyscope::test::run_shell("LD_DEBUG=libs " + keyscope::test::keyscope_command(args) + " 2>&1 >/dev/null");
}

void expect_no_osmesa(const std::string& args) {
  const CliRun run = run_traced(args);
  ASSERT_EQ(run.code, 0) << args << "\n" << run.out;
  // The trace is there at all (the loader honours LD_DEBUG): else the checks below prove nothing.
  ASSERT_NE(run.out.find("libc.so"), std::string::npos) << args << ": no loader trace\n" << run.out;
  EXPECT_EQ(run.out.find("libOSMesa"), std::string::npos) << args << " loads libOSMesa";
  EXPECT_EQ(run.out.find("libLLVM"), std::string::npos) << args << " loads libLLVM";
}

TEST(CliLazyOsmesa, CommandsThatDrawNothingNeverLoadOsmesa) {
  const std::string json = (std::filesystem::path(KEYSCOPE_BINARY_DIR) / "test_cli_lazy_osmesa.json").string();
  expect_no_osmesa("--help");
  expect_no_osmesa("extract " + cmu("01_01.bvh") + " --json " + json);
  expect_no_osmesa("info " + cmu("01_01.bvh"));
  std::filesystem::remove(json);
}

#ifdef KEYSCOPE_HAS_VIEWER
TEST(CliLazyOsmesa, RenderLoadsOsmesaAndDraws) {
  const std::filesystem::path out = std::filesystem::path(KEYSCOPE_BINARY_DIR) / "test_cli_lazy_osmesa.png";
  std::filesystem::remove(out);
  const CliRun run = run_traced("render " + cmu("01_01.bvh") + " --size 320x200 --view viewport --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find("libOSMesa.so"), std::string::npos) << "render should load libOSMesa";
  EXPECT_NE(run.out.find("libLLVM"), std::string::npos) << "render should load libLLVM (llvmpipe)";
  EXPECT_GT(std::filesystem::file_size(out), 0u);
  std::filesystem::remove(out);
}
#endif

}  // namespace
