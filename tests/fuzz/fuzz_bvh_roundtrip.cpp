// libFuzzer target: read, write, read again, compare. Whatever the reader accepts, the writer
// must write so that the reader gives back the same clip (the writer promises exact values), and
// a chosen set of frames (first, last, first again) must come back as those rows.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "keyscope/motion/bvh_reader.hpp"
#include "keyscope/motion/bvh_writer.hpp"

namespace {

using keyscope::motion::Clip;

void require(bool condition, const char* what, const std::string& detail = {}) {
  if (!condition) {
    std::fprintf(stderr, "fuzz_bvh_roundtrip: violated: %s %s\n", what, detail.c_str());
    std::abort();
  }
}

void require_same_skeleton(const Clip& a, const Clip& b) {
  require(a.joints.size() == b.joints.size(), "joint count");
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    require(a.joints[j].name == b.joints[j].name, "joint name", a.joints[j].name);
    require(a.joints[j].parent == b.joints[j].parent, "parent");
    require(a.joints[j].is_end_site == b.joints[j].is_end_site, "end site");
    require(a.joints[j].offset == b.joints[j].offset, "offset");
    require(a.joints[j].channels == b.joints[j].channels, "channels");
  }
  require(a.channel_count == b.channel_count, "channel count");
  require(a.frame_time == b.frame_time, "frame time");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace keyscope::motion;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const BvhReadResult first = read_bvh(text, "fuzz.bvh");
  if (!first.ok()) return 0;
  const Clip& clip = *first.clip;

  const std::string written = write_bvh(clip);
  const BvhReadResult again = read_bvh(written, "written.bvh");
  require(again.ok(), "written clip reads", again.error ? again.error->to_string() + "\n" + written : "");
  require_same_skeleton(clip, *again.clip);
  require(again.clip->frame_count == clip.frame_count, "frame count");
  require(again.clip->values == clip.values, "values");

  if (clip.frame_count > 0) {
    const std::vector<int> frames = {0, clip.frame_count - 1, 0};
    const BvhReadResult chosen = read_bvh(write_bvh(clip, frames), "chosen.bvh");
    require(chosen.ok(), "written frames read");
    require_same_skeleton(clip, *chosen.clip);
    require(chosen.clip->frame_count == 3, "three frames written");
    for (int row = 0; row < 3; ++row) {
      const auto expected = clip.frame(frames[row]);
      const auto got = chosen.clip->frame(row);
      require(std::equal(expected.begin(), expected.end(), got.begin(), got.end()), "chosen row");
    }
  }
  return 0;
}
