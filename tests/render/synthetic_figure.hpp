#pragma once
// A synthetic walking figure built in code (plain joint positions, no motion model): the
// renderer's screenshot tests draw it at fixed frames. Units are centimetres.
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace keyscope::test {

struct SyntheticFigure {
  std::vector<std::string> names;
  std::vector<int> parents;          // -1 for the root, parents before children
  std::vector<glm::vec3> offsets;    // from the parent, in the rest pose (cm)
};

// 24 joints: hips, spine, chest, neck, head (+ end), collars, arms, hands (+ ends), legs, feet,
// toes (+ ends).
SyntheticFigure synthetic_figure();

// World joint positions at a frame of a 1-second walk cycle at 60 frames per second: legs and
// arms swing, knees and elbows bend, the hips bob and travel forward (+Z) 1.3 m per second.
std::vector<glm::vec3> synthetic_walk_pose(const SyntheticFigure& figure, int frame);

}  // namespace keyscope::test
