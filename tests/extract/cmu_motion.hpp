#pragma once
// A CMU clip of Debian's assimp-testmodels as the extraction sees it; a missing or unreadable
// file fails the test (the set-up is broken then) and gives an empty clip.
#include <gtest/gtest.h>

#include <string>

#include "keyscope/base/motion_data.hpp"
#include "keyscope/motion/bvh_reader.hpp"

namespace keyscope::testing {

inline base::MotionData load_cmu_motion(const std::string& name) {
  const auto result = motion::read_bvh_file(std::string(KEYSCOPE_CMU_DIR) + "/" + name);
  if (!result.ok()) {
    ADD_FAILURE() << name << ": " << result.error->to_string();
    return {};
  }
  return motion::to_motion_data(*result.clip);
}

}  // namespace keyscope::testing
