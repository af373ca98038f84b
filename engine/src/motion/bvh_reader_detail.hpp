#pragma once
// The reader's other entry points, for tests only (they have engine/src/motion on their include
// path): the same reader with every motion row read byte by byte (the path read_bvh falls back
// to for any row not of the usual shape), or with the two-thread path from any size. The
// differential tests hold read_bvh's paths to the byte-by-byte one.

#include <cstddef>
#include <string_view>

#include "keyscope/motion/bvh_reader.hpp"

namespace keyscope::motion::detail {

// How the motion rows are read. read_bvh uses the defaults.
struct RowReading {
  bool wide_rows = true;  // rows of the usual shape from SSE2 masks; false: every row byte by byte
  // Motion sections of at least this many bytes are read by two threads (wide_rows only). About
  // a megabyte: a thread's start costs tens of microseconds, a megabyte of rows about a
  // millisecond. Tests set 0 to take the two-thread path on small inputs.
  std::size_t two_threads_from_bytes = std::size_t{1} << 20;
};

BvhReadResult read_bvh_with(std::string_view text, std::string_view source_name, const BvhLimits& limits,
                            const RowReading& options);

BvhReadResult read_bvh_byte_by_byte(std::string_view text, std::string_view source_name, const BvhLimits& limits = {});

}  // namespace keyscope::motion::detail
