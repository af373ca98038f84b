// libFuzzer target: key-frame extraction on fuzzed motion. The decoding of the bytes and the
// properties checked are in extract_case.hpp, shared with the ctest suite that replays the seeds
// and the crashes found (tests/corpus/test_fuzz_crashes.cpp). A violated property aborts.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "extract_case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const keyscope::fuzz::ExtractCase c = keyscope::fuzz::decode_extract_case(data, size);
  const std::vector<std::string> violated = keyscope::fuzz::extract_case_violations(c);
  if (!violated.empty()) {
    for (const std::string& what : violated) std::fprintf(stderr, "fuzz_extract: violated: %s\n", what.c_str());
    std::abort();
  }
  return 0;
}
