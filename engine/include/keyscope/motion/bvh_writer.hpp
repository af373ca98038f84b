#pragma once
// Writing a Clip as BVH text. Numbers are written in their shortest form that reads back to
// the same double (std::to_chars), so read_bvh(write_bvh(clip)) gives the clip's values back
// exactly, not just within printed precision.

#include <filesystem>
#include <span>
#include <string>

#include "keyscope/motion/clip.hpp"

namespace keyscope::motion {

// The whole clip.
std::string write_bvh(const Clip& clip);

// Only the listed frames (0-based, in the order given, repeats allowed), e.g. a key set.
// Throws std::out_of_range for a frame outside 0..frame_count-1.
std::string write_bvh(const Clip& clip, std::span<const int> frames);

// Writes through keyscope::io::write_file_atomic: an interrupted write leaves the old file or
// none. Throws keyscope::io::FileWriteError (and std::out_of_range as above).
void write_bvh_file(const std::filesystem::path& path, const Clip& clip);
void write_bvh_file(const std::filesystem::path& path, const Clip& clip, std::span<const int> frames);

}  // namespace keyscope::motion
