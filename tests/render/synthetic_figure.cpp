#include "synthetic_figure.hpp"

#include <cmath>
#include <numbers>

#include <glm/gtc/quaternion.hpp>

namespace keyscope::test {

SyntheticFigure synthetic_figure() {
  SyntheticFigure f;
  const auto add = [&f](const char* name, int parent, glm::vec3 offset) {
    f.names.emplace_back(name);
    f.parents.push_back(parent);
    f.offsets.push_back(offset);
    return static_cast<int>(f.names.size()) - 1;
  };
  const int hips = add("Hips", -1, {0, 96, 0});
  const int spine = add("Spine", hips, {0, 11, -1});
  const int chest = add("Chest", spine, {0, 17, 0});
  const int neck = add("Neck", chest, {0, 20, 1});
  const int head = add("Head", neck, {0, 9, 1});
  add("HeadEnd", head, {0, 17, 1});
  for (const float side : {1.0f, -1.0f}) {
    const bool left = side > 0;
    const int collar = add(left ? "LeftCollar" : "RightCollar", chest, {side * 3, 16, 0});
    const int shoulder = add(left ? "LeftShoulder" : "RightShoulder", collar, {side * 15, 0, 0});
    const int elbow = add(left ? "LeftElbow" : "RightElbow", shoulder, {0, -29, 0});
    const int wrist = add(left ? "LeftWrist" : "RightWrist", elbow, {0, -26, 0});
    add(left ? "LeftHandEnd" : "RightHandEnd", wrist, {0, -10, 1});
  }
  for (const float side : {1.0f, -1.0f}) {
    const bool left = side > 0;
    const int hip = add(left ? "LeftHip" : "RightHip", hips, {side * 9, -5, 0});
    const int knee = add(left ? "LeftKnee" : "RightKnee", hip, {0, -42, 0});
    const int ankle = add(left ? "LeftAnkle" : "RightAnkle", knee, {0, -41, 0});
    add(left ? "LeftToe" : "RightToe", ankle, {0, -6, 14});
  }
  return f;
}

std::vector<glm::vec3> synthetic_walk_pose(const SyntheticFigure& figure, int frame) {
  const float pi = std::numbers::pi_v<float>;
  const float phase = 2.0f * pi * static_cast<float>(frame) / 60.0f;
  const std::size_t n = figure.parents.size();
  std::vector<glm::quat> local(n, glm::quat(1, 0, 0, 0));
  const auto about_x = [](float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(1, 0, 0)); };
  const auto about_z = [](float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1)); };
  const auto about_y = [](float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0)); };
  for (std::size_t j = 0; j < n; ++j) {
    const std::string& name = figure.names[j];
    const bool left = name.rfind("Left", 0) == 0;
    // The legs swing in opposite phase; each arm swings against its leg.
    const float swing = std::sin(phase + (left ? 0.0f : pi));
    const float side = left ? 1.0f : -1.0f;
    // A negative rotation about X brings a hanging limb forward (+Z).
    if (name.ends_with("Hip")) local[j] = about_x(-28.0f * swing);
    if (name.ends_with("Knee")) local[j] = about_x(30.0f + 30.0f * std::sin(phase + (left ? -1.2f : pi - 1.2f)));
    if (name.ends_with("Ankle")) local[j] = about_x(-8.0f * swing);
    if (name.ends_with("Shoulder")) local[j] = about_x(22.0f * swing) * about_z(side * 8.0f);
    if (name.ends_with("Elbow")) local[j] = about_x(-25.0f + 10.0f * swing);
    if (name == "Spine") local[j] = about_y(6.0f * std::sin(phase));
    if (name == "Chest") local[j] = about_y(-10.0f * std::sin(phase)) * about_x(5.0f);
    if (name == "Head") local[j] = about_x(-6.0f);
  }
  std::vector<glm::quat> world_rotation(n);
  std::vector<glm::vec3> position(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int parent = figure.parents[j];
    if (parent < 0) {
      const float bob = 2.5f * std::cos(2.0f * phase);
      position[j] = figure.offsets[j] + glm::vec3(0.0f, bob, 130.0f * static_cast<float>(frame) / 60.0f);
      world_rotation[j] = about_y(4.0f * std::sin(phase)) * local[j];
    } else {
      const auto p = static_cast<std::size_t>(parent);
      position[j] = position[p] + world_rotation[p] * figure.offsets[j];
      world_rotation[j] = world_rotation[p] * local[j];
    }
  }
  return position;
}

}  // namespace keyscope::test
