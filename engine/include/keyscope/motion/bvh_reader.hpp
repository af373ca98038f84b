#pragma once
// Reading BVH (Biovision Hierarchy) text into a Clip. See docs/bvh-reader.md for the
// grammar accepted, the variants tolerated and the decisions taken (several ROOTs, extra rows).

#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

#include "keyscope/motion/bvh_limits.hpp"
#include "keyscope/motion/clip.hpp"
#include "keyscope/motion/diagnostic.hpp"

namespace keyscope::motion {

// Either a clip or the error that stopped reading; warnings in both cases.
struct BvhReadResult {
  std::optional<Clip> clip;
  std::optional<BvhError> error;
  std::vector<BvhWarning> warnings;

  bool ok() const { return clip.has_value(); }
};

// Reads BVH text held in memory. `source_name` is what diagnostics call the input (usually the
// file path). Never throws for bad input (only std::bad_alloc could escape).
BvhReadResult read_bvh(std::string_view text, std::string_view source_name,
                       const BvhLimits& limits = {});

// Reads a BVH file. A file that cannot be read gives BvhErrorCode::FileUnreadable.
BvhReadResult read_bvh_file(const std::filesystem::path& path, const BvhLimits& limits = {});

}  // namespace keyscope::motion
