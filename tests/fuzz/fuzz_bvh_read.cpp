// libFuzzer target: the BVH reader on raw bytes. Beyond "no crash, no sanitizer report, no
// hang", every result must be self-consistent: a clip or an error (never both, never neither),
// errors placed on a real line, clips whose matrix, joints and columns agree. And the motion
// rows' fast paths (the SSE2 rows, the two-thread split, forced here on any size) must read as
// every row read byte by byte: the same error, warnings and values, bit for bit.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "bvh_reader_detail.hpp"
#include "keyscope/motion/bvh_reader.hpp"

namespace {

void require(bool condition, const char* what) {
  if (!condition) {
    std::fprintf(stderr, "fuzz_bvh_read: violated: %s\n", what);
    std::abort();
  }
}

bool same_diagnostic(const keyscope::motion::Diagnostic& a, const keyscope::motion::Diagnostic& b) {
  return a.file == b.file && a.line == b.line && a.column == b.column && a.frame == b.frame && a.channel == b.channel &&
         a.message == b.message;
}

bool same_reading(const keyscope::motion::BvhReadResult& a, const keyscope::motion::BvhReadResult& b) {
  if (a.ok() != b.ok() || a.warnings.size() != b.warnings.size()) return false;
  for (std::size_t i = 0; i < a.warnings.size(); ++i)
    if (a.warnings[i].code != b.warnings[i].code || !same_diagnostic(a.warnings[i], b.warnings[i])) return false;
  if (a.error) return a.error->code == b.error->code && same_diagnostic(*a.error, *b.error);
  // memcmp only on non-empty values: an empty vector's data() may be null.
  return a.clip->frame_count == b.clip->frame_count && a.clip->values.size() == b.clip->values.size() &&
         (a.clip->values.empty() ||
          std::memcmp(a.clip->values.data(), b.clip->values.data(), a.clip->values.size() * sizeof(double)) == 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace keyscope::motion;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const BvhReadResult result = read_bvh(text, "fuzz.bvh");
  const BvhReadResult byte_by_byte = detail::read_bvh_byte_by_byte(text, "fuzz.bvh");
  require(same_reading(result, byte_by_byte), "read_bvh reads as the byte-by-byte rows");
  require(same_reading(detail::read_bvh_with(text, "fuzz.bvh", {}, detail::RowReading{true, 0}), byte_by_byte),
          "the two-thread rows read as the byte-by-byte rows");
  require(result.clip.has_value() != result.error.has_value(), "exactly one of clip and error");
  for (const auto& warning : result.warnings) {
    require(warning.line >= 1, "warning has a line");
    (void)warning.to_string();
  }
  if (result.error) {
    const auto& error = *result.error;
    // Only a limit on the whole input has no place in the text (line 0).
    if (error.code != BvhErrorCode::InputTooLarge) {
      require(error.line >= 1 && error.column >= 1, "error has a line and a column");
    }
    require(!error.message.empty(), "error has a message");
    require(error.file == "fuzz.bvh", "error names the source");
    (void)error.to_string();
    return 0;
  }
  const Clip& clip = *result.clip;
  require(clip.frame_count >= 0 && clip.channel_count >= 0, "non-negative sizes");
  require(clip.values.size() ==
              static_cast<std::size_t>(clip.frame_count) * static_cast<std::size_t>(clip.channel_count),
          "values hold frames x channels");
  require(std::isfinite(clip.frame_time) && clip.frame_time > 0, "frame time positive, finite");
  for (double value : clip.values) require(std::isfinite(value), "values finite");
  int column = 0;
  for (std::size_t j = 0; j < clip.joints.size(); ++j) {
    const Joint& joint = clip.joints[j];
    require(joint.parent < static_cast<int>(j), "parent before child");
    require(joint.parent == -1 || !clip.joints[joint.parent].is_end_site, "end sites are leaves");
    require(joint.channels.size() <= 6, "at most six channels");
    require(!joint.is_end_site || joint.channels.empty(), "end sites have no channels");
    require(joint.offset.allFinite(), "offsets finite");
    if (!joint.channels.empty()) {
      require(joint.first_column == column, "columns in file order");
    }
    column += static_cast<int>(joint.channels.size());
  }
  require(column == clip.channel_count, "channel count is the sum over joints");
  for (int c = 0; c < clip.channel_count; ++c) {
    require(clip.joint_of_column(c) >= 0, "every column has a joint");
    (void)clip.column_label(c);
  }
  const auto motion = to_motion_data(clip);
  require(motion.frame_count() == clip.frame_count, "motion data frames");
  require(motion.channel_count() == clip.channel_count, "motion data channels");
  return 0;
}
