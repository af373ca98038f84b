#pragma once
// The reader's second entry point, for tests only (they have engine/src/motion on their include
// path): the same reader with every motion row read byte by byte, the path read_bvh falls back
// to for any row that is not of the usual shape. The differential tests hold read_bvh to it.

#include <string_view>

#include "keyscope/motion/bvh_reader.hpp"

namespace keyscope::motion::detail {

BvhReadResult read_bvh_byte_by_byte(std::string_view text, std::string_view source_name, const BvhLimits& limits = {});

}  // namespace keyscope::motion::detail
