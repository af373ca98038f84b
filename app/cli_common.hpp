#pragma once
// Helpers every sub-command shares: loading a clip with the reader's diagnostics on stderr,
// writing an output file atomically (both end the program through keyscope::cli::Exit), and the
// options of how a clip's motion is read.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "analysis/loaded_clip.hpp"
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

// The reading the options name. Throws analysis::InputError for a word the options do not take
// (the flags' checks admit none).
analysis::MotionReading reading_of(const MotionOptions& options);

// analysis::apply_reading with the options' reading: after a clip is read, before any forward
// kinematics, interpolation or extraction.
void apply_motion_options(motion::Clip& clip, const MotionOptions& options);

// Reads and loads the BVH file at `path` with the options' reading; the reader's warnings go to
// stderr ("warning: <file>:<line>:<col>: ..."). A file that does not read throws
// analysis::InputError (main.cpp prints it and exits 2).
std::shared_ptr<analysis::LoadedClip> read_clip(const std::string& path, const MotionOptions& options);

// Writes `bytes` to `path` through keyscope::io::write_file_atomic (the old file stays whole
// if the write fails). A failure goes to stderr and ends the command with Exit{1}.
void write_file_or_exit(const std::filesystem::path& path, std::string_view bytes);
// Runs `write`, a writer of `path` that goes through write_file_atomic (the BVH and glTF
// writers): a failure goes to stderr, naming the file, and ends the command with Exit{1}.
void write_or_exit(const std::filesystem::path& path, const std::function<void()>& write);

}  // namespace keyscope::cli
