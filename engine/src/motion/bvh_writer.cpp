#include "keyscope/motion/bvh_writer.hpp"

#include <charconv>
#include <stdexcept>
#include <vector>

#include "keyscope/io/atomic_file.hpp"

namespace keyscope::motion {
namespace {

// Shortest text that reads back to exactly the same double.
void append_number(std::string& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void append_indent(std::string& out, int depth) { out.append(static_cast<std::size_t>(depth), '\t'); }

void append_hierarchy(std::string& out, const Clip& clip) {
  out += "HIERARCHY\n";
  // Children lists once, so writing is linear in the joint count.
  std::vector<std::vector<int>> children(clip.joints.size());
  for (std::size_t i = 0; i < clip.joints.size(); ++i)
    if (clip.joints[i].parent >= 0) children[static_cast<std::size_t>(clip.joints[i].parent)].push_back(static_cast<int>(i));

  struct Pending {
    int joint;
    int depth;
    bool opened;  // false: write the header and body; true: write the closing brace
  };
  std::vector<Pending> stack;
  for (int root : clip.roots()) {
    stack.push_back({root, 0, false});
    while (!stack.empty()) {
      const Pending pending = stack.back();
      stack.pop_back();
      const Joint& joint = clip.joints[static_cast<std::size_t>(pending.joint)];
      if (pending.opened) {
        append_indent(out, pending.depth);
        out += "}\n";
        continue;
      }
      append_indent(out, pending.depth);
      if (joint.is_end_site) {
        out += "End Site";
        if (!joint.name.empty()) out += ' ' + joint.name;
      } else {
        out += joint.parent < 0 ? "ROOT " : "JOINT ";
        out += joint.name;
      }
      out += '\n';
      append_indent(out, pending.depth);
      out += "{\n";
      append_indent(out, pending.depth + 1);
      out += "OFFSET";
      for (int axis = 0; axis < 3; ++axis) {
        out += ' ';
        append_number(out, joint.offset[axis]);
      }
      out += '\n';
      if (!joint.is_end_site) {
        append_indent(out, pending.depth + 1);
        out += "CHANNELS " + std::to_string(joint.channels.size());
        for (ChannelType type : joint.channels) {
          out += ' ';
          out += channel_type_name(type);
        }
        out += '\n';
      }
      stack.push_back({pending.joint, pending.depth, true});
      const std::vector<int>& kids = children[static_cast<std::size_t>(pending.joint)];
      for (auto child = kids.rbegin(); child != kids.rend(); ++child) stack.push_back({*child, pending.depth + 1, false});
    }
  }
}

void append_row(std::string& out, const Clip& clip, int frame) {
  const std::span<const double> row = clip.frame(frame);
  for (std::size_t c = 0; c < row.size(); ++c) {
    if (c > 0) out += ' ';
    append_number(out, row[c]);
  }
  out += '\n';
}

std::string write(const Clip& clip, const std::vector<int>* frames) {
  std::string out;
  out.reserve(static_cast<std::size_t>(clip.frame_count) * static_cast<std::size_t>(clip.channel_count) * 8 + 4096);
  append_hierarchy(out, clip);
  const int count = frames ? static_cast<int>(frames->size()) : clip.frame_count;
  out += "MOTION\nFrames: " + std::to_string(count) + "\nFrame Time: ";
  append_number(out, clip.frame_time);
  out += '\n';
  // A clip without channels has rows of nothing; the reader takes their count from Frames:, so
  // none are written (else a 90-byte file with "Frames: 100000000" would write 100 MB of blanks).
  if (clip.channel_count > 0) {
    for (int i = 0; i < count; ++i) append_row(out, clip, frames ? (*frames)[static_cast<std::size_t>(i)] : i);
  }
  return out;
}

std::vector<int> checked_frames(const Clip& clip, std::span<const int> frames) {
  for (int frame : frames)
    if (frame < 0 || frame >= clip.frame_count)
      throw std::out_of_range("frame " + std::to_string(frame) + " is outside the clip's 0.." +
                              std::to_string(clip.frame_count - 1));
  return {frames.begin(), frames.end()};
}

}  // namespace

std::string write_bvh(const Clip& clip) { return write(clip, nullptr); }

std::string write_bvh(const Clip& clip, std::span<const int> frames) {
  const std::vector<int> chosen = checked_frames(clip, frames);
  return write(clip, &chosen);
}

void write_bvh_file(const std::filesystem::path& path, const Clip& clip) {
  io::write_file_atomic(path, write_bvh(clip));
}

void write_bvh_file(const std::filesystem::path& path, const Clip& clip, std::span<const int> frames) {
  io::write_file_atomic(path, write_bvh(clip, frames));
}

}  // namespace keyscope::motion
