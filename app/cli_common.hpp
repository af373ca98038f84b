#pragma once
// Helpers every sub-command shares: loading a clip with the reader's diagnostics on stderr, and
// writing an output file atomically. Both end the program through keyscope::cli::Exit.

#include <filesystem>
#include <string_view>

#include "keyscope/motion/clip.hpp"

namespace keyscope::cli {

// Reads the BVH file at `path`. Warnings go to stderr ("<file>:<line>:<col>: warning: ...");
// an error goes to stderr ("<file>:<line>:<col>: error: ...") and ends the command with
// Exit{2} (bad input).
motion::Clip load_clip_or_exit(const std::filesystem::path& path);

// Writes `bytes` to `path` through keyscope::io::write_file_atomic (the old file stays whole
// if the write fails). A failure goes to stderr and ends the command with Exit{1}.
void write_file_or_exit(const std::filesystem::path& path, std::string_view bytes);

}  // namespace keyscope::cli
