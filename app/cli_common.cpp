#include "cli_common.hpp"

#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "analysis/errors.hpp"

namespace keyscope::cli {

namespace {

// --position-channels' words, motion::to_string's (the model's one list of them).
std::vector<std::string> position_channel_words() {
  return {std::string(motion::to_string(motion::PositionChannels::Replace)),
          std::string(motion::to_string(motion::PositionChannels::Add))};
}

}  // namespace

void add_motion_options(CLI::App& command, MotionOptions& options) {
  command
      .add_option("--position-channels", options.position_channels,
                  "how position channels on a joint read: replace (default: the channel is the joint's "
                  "translation from its parent on its axis, in place of that OFFSET component; Blender's "
                  "reading, e.g. Bandai Namco or Mixamo files with six channels on every joint) or add "
                  "(a displacement added to OFFSET); the same for files whose OFFSET is 0 on those axes, "
                  "like the CMU clips (docs/motion-model.md)")
      ->check(CLI::IsMember(position_channel_words()))
      ->default_str(std::string(motion::to_string(motion::PositionChannels::Replace)));
  command
      .add_option("--euler-filter", options.euler_filter,
                  "on (default): make every joint's Euler angles continuous in time right after reading (no "
                  "+-360 wraps, no switches between the two triples of a rotation; the same poses), so that "
                  "interpolation, Eq. 7, every method, reduce and the viewer never go the long way round; off: "
                  "the file's numbers as they are (docs/paper-readings.md, \"Real motion capture\")")
      ->check(CLI::IsMember({"on", "off"}))
      ->default_str("on");
}

analysis::MotionReading reading_of(const MotionOptions& options) {
  analysis::MotionReading reading;
  if (!motion::parse_position_channels(options.position_channels, reading.position_channels))
    throw analysis::InputError("--position-channels: expected " + position_channel_words()[0] + " or " +
                               position_channel_words()[1] + ", found \"" + options.position_channels + "\"");
  if (options.euler_filter != "on" && options.euler_filter != "off")
    throw analysis::InputError("--euler-filter: expected on or off, found \"" + options.euler_filter + "\"");
  reading.euler_filter = options.euler_filter == "on";
  return reading;
}

void apply_motion_options(motion::Clip& clip, const MotionOptions& options) {
  analysis::apply_reading(clip, reading_of(options));
}

std::shared_ptr<analysis::LoadedClip> read_clip(const std::string& path, const MotionOptions& options) {
  std::shared_ptr<analysis::LoadedClip> clip = analysis::read_clip(path, reading_of(options));
  for (const motion::BvhWarning& warning : clip->warnings) std::cerr << "warning: " << warning.to_string() << '\n';
  return clip;
}

void write_file_or_exit(const std::filesystem::path& path, std::string_view bytes) {
  try {
    io::write_file_atomic(path, bytes);
  } catch (const io::FileWriteError& error) {
    std::cerr << "error: " << error.what() << '\n';
    throw Exit{1};
  }
}

void write_or_exit(const std::filesystem::path& path, const std::function<void()>& write) {
  try {
    write();
  } catch (const io::FileWriteError& error) {
    std::cerr << "error: " << error.what() << '\n';  // it names the file
    throw Exit{1};
  } catch (const std::exception& error) {
    std::cerr << "error: " << path.string() << ": " << error.what() << '\n';
    throw Exit{1};
  }
}

}  // namespace keyscope::cli
