#pragma once
// Until engine's keyscope/io/atomic_file.hpp lands: write a temporary file next to the target,
// flush it, then rename it over the target (rename is atomic within one file system).
#include <cstdint>
#include <filesystem>
#include <vector>

namespace keyscope::render::detail {
void write_file_atomically(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);
}
