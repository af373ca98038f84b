#pragma once
// Runs the built keyscope executable for the end-to-end CLI tests: exit code and output.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace keyscope::test {

struct CliRun {
  int code = -1;
  std::string out;
};

// `args` after the binary's path; stderr is merged into `out` or dropped.
inline CliRun run_keyscope(const std::string& args, bool merge_stderr) {
  const std::string command = std::string(KEYSCOPE_BINARY_DIR) + "/app/keyscope " + args +
                              (merge_stderr ? " 2>&1" : " 2>/dev/null");
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  std::array<char, 4096> buffer{};
  std::size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.out.append(buffer.data(), n);
  const int status = pclose(pipe);
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline std::string cmu(const char* name) { return std::string(KEYSCOPE_CMU_DIR) + "/" + name; }

}  // namespace keyscope::test
