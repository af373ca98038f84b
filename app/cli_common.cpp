#include "cli_common.hpp"

#include <iostream>

#include "commands.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/clip_analysis.hpp"

namespace keyscope::cli {

motion::Clip load_clip_or_exit(const std::filesystem::path& path) {
  motion::BvhReadResult result = motion::read_bvh_file(path);
  for (const motion::BvhWarning& warning : result.warnings) std::cerr << warning.to_string("warning") << '\n';
  if (!result.ok()) {
    std::cerr << result.error->to_string("error") << '\n';
    throw Exit{2};
  }
  // Continuous angles before anything interpolates or differences them (clip_analysis.hpp).
  motion::make_angles_continuous(*result.clip);
  return std::move(*result.clip);
}

void write_file_or_exit(const std::filesystem::path& path, std::string_view bytes) {
  try {
    io::write_file_atomic(path, bytes);
  } catch (const io::FileWriteError& error) {
    std::cerr << "error: " << error.what() << '\n';
    throw Exit{1};
  }
}

}  // namespace keyscope::cli
