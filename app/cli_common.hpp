#pragma once
// Helpers every sub-command shares: loading a clip with the reader's diagnostics on stderr,
// writing an output file atomically (both end the program through keyscope::cli::Exit), and the
// options of how a clip's motion is read.

#include <filesystem>
#include <string>
#include <string_view>

#include "keyscope/motion/clip.hpp"

namespace CLI {
class App;
}

namespace keyscope::cli {

// How the commands that read a clip for its motion (info, extract, compare, table, batch,
// reduce, render, view and the bare `keyscope FILE`) interpret it: the one place such options
// are declared, added to a command and applied to a clip. A new option goes into all three
// functions below and every command has it.
struct MotionOptions {
  std::string position_channels = "replace";  // replace | add (motion::PositionChannels)
  std::string euler_filter = "on";            // on | off (motion::make_angles_continuous)
};

// Adds --position-channels and --euler-filter to `command` (checked: a bad word is an error
// naming the option and the allowed words).
void add_motion_options(CLI::App& command, MotionOptions& options);

// Sets the clip's reading from the options and, unless --euler-filter off, makes its angles
// continuous (the report in Clip::angle_filter): after it is read, before any forward
// kinematics, interpolation or extraction.
void apply_motion_options(motion::Clip& clip, const MotionOptions& options);

// Reads the BVH file at `path`. Warnings go to stderr ("<file>:<line>:<col>: warning: ...");
// an error goes to stderr ("<file>:<line>:<col>: error: ...") and ends the command with
// Exit{2} (bad input).
motion::Clip load_clip_or_exit(const std::filesystem::path& path);

// Writes `bytes` to `path` through keyscope::io::write_file_atomic (the old file stays whole
// if the write fails). A failure goes to stderr and ends the command with Exit{1}.
void write_file_or_exit(const std::filesystem::path& path, std::string_view bytes);

}  // namespace keyscope::cli
