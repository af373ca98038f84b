#pragma once
// The Bandai Namco clips (CC BY-NC 4.0): a shared corpus beside the repository, read where it is
// (KEYSCOPE_BANDAI_NAMCO_DIR, set once in tests/CMakeLists.txt) and never copied in. Every test
// that reads them takes the list from here and skips, saying so, when it is empty (a fresh clone).

#include <algorithm>
#include <filesystem>
#include <system_error>
#include <vector>

namespace keyscope::test {

// The folder's .bvh files in name order; empty when the folder is absent.
inline std::vector<std::filesystem::path> bandai_namco_clips() {
  std::vector<std::filesystem::path> clips;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(KEYSCOPE_BANDAI_NAMCO_DIR, error))
    if (entry.path().extension() == ".bvh") clips.push_back(entry.path());
  std::sort(clips.begin(), clips.end());
  return clips;
}

}  // namespace keyscope::test

#define SKIP_WITHOUT_BANDAI_NAMCO(clips)                                                                     \
  if ((clips).empty())                                                                                       \
  GTEST_SKIP() << "no Bandai Namco clips in " KEYSCOPE_BANDAI_NAMCO_DIR " (a fresh clone has none; they are " \
                  "a shared corpus beside the repository)"
