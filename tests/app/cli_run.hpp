#pragma once
// Runs the built keyscope executable for the end-to-end CLI tests: exit code and output.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

namespace keyscope::test {

struct CliRun {
  int code = -1;
  std::string out;
};

// Runs `command` through the shell: its exit code and stdout.
inline CliRun run_shell(const std::string& command) {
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

inline std::string keyscope_command(const std::string& args) {
  return std::string(KEYSCOPE_BINARY_DIR) + "/app/keyscope " + args;
}

// `args` after the binary's path; stderr is merged into `out` or dropped.
inline CliRun run_keyscope(const std::string& args, bool merge_stderr) {
  return run_shell(keyscope_command(args) + (merge_stderr ? " 2>&1" : " 2>/dev/null"));
}

struct CliRunApart {
  int code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// `args` after the binary's path, stdout and stderr apart (stderr through a file of its own, so
// that tests running in parallel never share one).
inline CliRunApart run_keyscope_apart(const std::string& args) {
  std::string err_path = std::string(KEYSCOPE_BINARY_DIR) + "/keyscope_stderr_XXXXXX";
  const int fd = mkstemp(err_path.data());
  if (fd < 0) return {};
  close(fd);
  const CliRun run = run_shell(keyscope_command(args) + " 2>" + err_path + " </dev/null");
  std::ifstream err_file(err_path, std::ios::binary);
  CliRunApart apart{run.code, run.out, {std::istreambuf_iterator<char>(err_file), std::istreambuf_iterator<char>()}};
  std::remove(err_path.c_str());
  return apart;
}

inline std::string cmu(const char* name) { return std::string(KEYSCOPE_CMU_DIR) + "/" + name; }

}  // namespace keyscope::test
