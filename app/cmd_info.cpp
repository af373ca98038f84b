// `keyscope info FILE.bvh [--json] [--position-channels replace|add]`: what a clip holds (joint
// tree, channels and rotation order, frames, timing), what can be guessed about it (height and
// unit, the cgspeed T-pose frame), which reading of its position channels applies and whether the
// other one would pose it differently, and the reader's warnings. Bad input: the reader's error on
// stderr, exit 2.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "analysis/clip_checks.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip_analysis.hpp"

namespace keyscope::cli {
namespace {

struct InfoOptions {
  std::string path;
  bool json = false;
  MotionOptions motion;
};

std::string rotation_order(const motion::Joint& joint) {
  std::string order;
  for (motion::ChannelType type : joint.channels)
    if (motion::is_rotation(type)) order += "XYZ"[static_cast<int>(motion::channel_axis(type))];
  return order;
}

int depth_of(const motion::Clip& clip, int joint) {
  int depth = 0;
  for (int parent = clip.joints[joint].parent; parent >= 0; parent = clip.joints[parent].parent) ++depth;
  return depth;
}

std::string fixed(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

std::string display_name(const motion::Joint& joint) {
  if (!joint.is_end_site) return joint.name;
  return joint.name.empty() ? std::string("End Site") : "End Site " + joint.name;
}

// One line of the text output: the reading in force, and whether it matters for this clip.
std::string position_channels_text(const motion::Clip& clip) {
  const motion::PositionChannelUse use = motion::position_channel_use(clip);
  const int joints = use.joints_with_position_channels;
  std::string text = std::string(motion::to_string(clip.position_channels)) + " (" + std::to_string(joints) +
                     (joints == 1 ? " joint" : " joints") + " with position channels; ";
  if (use.readings_differ())
    text += "add and replace differ on " + std::to_string(use.joints_where_readings_differ) +
            " of them, whose OFFSET is not 0 on a channel's axis)";
  else
    text += "add and replace give the same poses)";
  return text;
}

// What KeyScope's analysis sees of the clip beyond its header: the Euler filter's report (the
// clip is filtered, as every command reads it) and the marker glitches.
struct ClipFindings {
  base::AngleContinuity continuity;
  std::vector<extract::Glitch> glitches;
};

ClipFindings analyse(const motion::Clip& clip) {
  ClipFindings findings;
  // The Euler filter ran in apply_motion_options (unless --euler-filter off: nothing removed).
  findings.continuity = clip.angle_filter.value_or(base::AngleContinuity{});
  findings.glitches = analysis::find_glitches(clip);
  return findings;
}

std::string glitch_joint_name(const motion::Clip& clip, const extract::Glitch& glitch) {
  const int index = motion::joint_index_of_motion_joint(clip, glitch.joint);
  return index >= 0 ? clip.joints[static_cast<std::size_t>(index)].name : std::string();
}

nlohmann::json info_json(const motion::Clip& clip, const std::vector<motion::BvhWarning>& warnings,
                         const ClipFindings& findings) {
  const motion::UnitsGuess units = motion::guess_units(clip);
  const motion::PositionChannelUse use = motion::position_channel_use(clip);
  nlohmann::json joints = nlohmann::json::array();
  for (std::size_t i = 0; i < clip.joints.size(); ++i) {
    const motion::Joint& joint = clip.joints[i];
    nlohmann::json channels = nlohmann::json::array();
    for (motion::ChannelType type : joint.channels) channels.push_back(std::string(motion::channel_type_name(type)));
    joints.push_back({{"name", joint.name},
                      {"parent", joint.parent},
                      {"depth", depth_of(clip, static_cast<int>(i))},
                      {"end_site", joint.is_end_site},
                      {"offset", {joint.offset.x(), joint.offset.y(), joint.offset.z()}},
                      {"channels", channels},
                      {"first_column", joint.first_column},
                      {"rotation_order", rotation_order(joint)}});
  }
  nlohmann::json warning_list = nlohmann::json::array();
  for (const motion::BvhWarning& warning : warnings)
    warning_list.push_back({{"code", std::string(motion::warning_code_name(warning.code))},
                            {"line", warning.line},
                            {"column", warning.column},
                            {"message", warning.message},
                            {"text", warning.to_string("warning")}});
  const bool tpose = analysis::first_frame_is_tpose(clip);
  nlohmann::json glitches = nlohmann::json::array();
  for (const extract::Glitch& g : findings.glitches)
    glitches.push_back({{"frame", g.first_frame},
                        {"frames", g.frames},
                        {"joint", glitch_joint_name(clip, g)},
                        {"size_degrees", g.size_degrees}});
  return {{"file", clip.source_name},
          {"frames", clip.frame_count},
          {"frame_time", clip.frame_time},
          {"fps", clip.fps()},
          {"duration", clip.duration()},
          {"channel_count", clip.channel_count},
          {"joint_count", clip.joint_count()},
          {"end_site_count", clip.end_site_count()},
          {"root_count", clip.roots().size()},
          {"height", units.skeleton_height},
          {"units", std::string(motion::unit_name(units.unit))},
          {"height_m", units.height_in_meters},
          {"tpose_frame", tpose ? nlohmann::json(0) : nlohmann::json(nullptr)},
          {"continuous_angles",
           {{"filtered", clip.angle_filter.has_value()},
            {"wraps_removed", findings.continuity.wraps},
            {"flips_removed", findings.continuity.flips},
            {"values_changed", findings.continuity.changed_values}}},
          {"glitches", glitches},
          {"position_channels",
           {{"reading", std::string(motion::to_string(clip.position_channels))},
            {"joints_with_position_channels", use.joints_with_position_channels},
            {"joints_where_readings_differ", use.joints_where_readings_differ},
            {"readings_differ", use.readings_differ()}}},
          {"warnings", warning_list},
          {"joints", joints}};
}

void print_text(const motion::Clip& clip, const std::vector<motion::BvhWarning>& warnings, const ClipFindings& findings) {
  const motion::UnitsGuess units = motion::guess_units(clip);
  std::cout << clip.source_name << '\n'
            << "  frames:      " << clip.frame_count << '\n'
            << "  frame time:  " << clip.frame_time << " s (" << fixed(clip.fps(), 2) << " fps)\n"
            << "  duration:    " << fixed(clip.duration(), 3) << " s\n"
            << "  joints:      " << clip.joint_count() << " + " << clip.end_site_count() << " end sites"
            << (clip.roots().size() > 1 ? ", " + std::to_string(clip.roots().size()) + " roots" : std::string()) << '\n'
            << "  channels:    " << clip.channel_count << '\n'
            << "  height:      " << fixed(units.skeleton_height, 3) << " file units; units guess: "
            << motion::unit_name(units.unit) << " (" << fixed(units.height_in_meters, 2) << " m)\n"
            << "  T-pose frame: "
            << (analysis::first_frame_is_tpose(clip) ? "0 (the cgspeed conversion's extra pose; kept)" : "none") << '\n'
            << "  position channels: " << position_channels_text(clip) << '\n'
            << "  angles:      "
            << (clip.angle_filter ? std::to_string(findings.continuity.wraps) + " wraps and " +
                                        std::to_string(findings.continuity.flips) +
                                        " flips removed (the Euler filter: continuous in time, the same poses)"
                                  : std::string("as the file writes them (--euler-filter off)"))
            << '\n'
            << "  glitches:    " << findings.glitches.size()
            << (findings.glitches.empty() ? "" : " (joint jumps away and back within 3 frames; bridged by the extraction)") << '\n';
  for (const extract::Glitch& g : findings.glitches)
    std::cout << "    frame " << g.first_frame << (g.frames > 1 ? "-" + std::to_string(g.first_frame + g.frames - 1) : "")
              << "  " << glitch_joint_name(clip, g) << "  " << fixed(g.size_degrees, 1) << " deg\n";
  std::cout << "  warnings:    " << warnings.size() << '\n';
  for (const motion::BvhWarning& warning : warnings) std::cout << "    " << warning.to_string("warning") << '\n';
  std::cout << "joint tree (channels, rotation order):\n";
  for (std::size_t i = 0; i < clip.joints.size(); ++i) {
    const motion::Joint& joint = clip.joints[i];
    std::cout << std::string(2 + 2 * static_cast<std::size_t>(depth_of(clip, static_cast<int>(i))), ' ') << display_name(joint);
    if (!joint.is_end_site) {
      std::cout << "  [" << joint.channels.size();
      for (motion::ChannelType type : joint.channels) std::cout << ' ' << motion::channel_type_name(type);
      std::cout << ']';
      const std::string order = rotation_order(joint);
      if (!order.empty()) std::cout << "  " << order;
    }
    std::cout << '\n';
  }
}

}  // namespace

void register_info(CLI::App& app) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* command = app.add_subcommand(
      "info",
      "Describe a BVH clip: joint tree with each joint's channels and rotation order, channel count, "
      "frames, frame time, fps, duration, skeleton height and units guess, T-pose frame, the reading of the "
      "position channels (and whether add and replace differ for this file), the wraps and flips the Euler "
      "filter removes, marker glitches (frame, joint, size), reader warnings. "
      "Exit 0 on success, 2 on a bad file (the error, with file, line and column, on stderr).");
  command->add_option("FILE", options->path, "the .bvh file")->required();
  command->add_flag("--json", options->json,
                    "print one JSON object instead of text (fields: file, frames, frame_time, fps, duration, "
                    "channel_count, joint_count, end_site_count, root_count, height, units, height_m, "
                    "tpose_frame, position_channels{reading, joints_with_position_channels, "
                    "joints_where_readings_differ, readings_differ}, continuous_angles{filtered, wraps_removed, "
                    "flips_removed, values_changed}, glitches[{frame, frames, joint, size_degrees}], warnings, joints)");
  add_motion_options(*command, options->motion);
  command->callback([options] {
    motion::BvhReadResult result = motion::read_bvh_file(options->path);
    if (!result.ok()) {
      std::cerr << result.error->to_string("error") << '\n';
      throw Exit{2};
    }
    apply_motion_options(*result.clip, options->motion);
    const ClipFindings findings = analyse(*result.clip);
    if (options->json) {
      std::cout << info_json(*result.clip, result.warnings, findings).dump(2) << '\n';
    } else {
      for (const motion::BvhWarning& warning : result.warnings) std::cerr << warning.to_string("warning") << '\n';
      print_text(*result.clip, result.warnings, findings);
    }
  });
}

}  // namespace keyscope::cli
