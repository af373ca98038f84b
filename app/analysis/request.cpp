#include "request.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>

#include "errors.hpp"
#include "loaded_clip.hpp"

namespace keyscope::analysis {
namespace {

std::string trim(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  const auto end = text.find_last_not_of(" \t\r");
  return std::string(text.substr(begin, end - begin + 1));
}

}  // namespace

bool parse_tolerance(std::string_view text, Tolerance& out) {
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || !std::isfinite(value) || value <= 0.0) return false;
  const std::string_view unit(end, static_cast<std::size_t>(text.data() + text.size() - end));
  const std::string given(text);
  if (unit == "cm") {
    out = {Tolerance::Kind::Position, value, given};
  } else if (unit == "mm") {
    out = {Tolerance::Kind::Position, value / 10.0, given};
  } else if (unit == "m") {
    out = {Tolerance::Kind::Position, value * 100.0, given};
  } else if (unit == "deg") {
    out = {Tolerance::Kind::Channel, value, given};
  } else {
    return false;
  }
  return true;
}

extract::Settings settings_for(const LoadedClip& clip, const Request& request) {
  extract::Settings settings = request.settings;
  switch (request.tpose) {
    case extract::LeadingTPose::Auto: settings.skip_leading_frames = clip.leading_tpose_frames; break;
    case extract::LeadingTPose::Keep: settings.skip_leading_frames = 0; break;
    case extract::LeadingTPose::Skip: settings.skip_leading_frames = clip.frame_count() > 1 ? 1 : 0; break;
  }
  settings.bridged_glitches =
      request.glitches == extract::GlitchHandling::Auto ? clip.glitches : std::vector<extract::Glitch>{};
  return settings;
}

std::vector<std::pair<std::string, double>> read_weights_file(const std::string& path, const motion::Clip& skeleton) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the weights file (expected hierarchy, equal or a file)");
  std::vector<std::pair<std::string, double>> weights;
  std::map<std::string, int> seen;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const std::string text = trim(std::string_view(line).substr(0, line.find('#')));
    if (text.empty()) continue;
    const auto space = text.find_last_of(" \t");
    if (space == std::string::npos) throw InputError(where + "expected '<joint name> <weight>', found \"" + text + "\"");
    const std::string name = trim(std::string_view(text).substr(0, space));
    const std::string value = text.substr(space + 1);
    double weight = 0.0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), weight);
    if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(weight) || weight < 0.0)
      throw InputError(where + "expected a weight >= 0 after the joint name, found \"" + value + "\"");
    if (skeleton.find_joint(name) < 0)
      throw InputError(where + "the clip " + skeleton.source_name + " has no joint named \"" + name + "\"");
    if (!seen.emplace(name, number).second)
      throw InputError(where + "joint \"" + name + "\" already weighted on line " + std::to_string(seen[name]));
    weights.emplace_back(name, weight);
  }
  return weights;
}

}  // namespace keyscope::analysis
