#include "viewer/key_export.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>

#include "analysis/run_bvh.hpp"
#include "analysis/run_json.hpp"
#include "gltf/gltf_model.hpp"
#include "keyscope/extract/words.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/motion/version.hpp"

namespace keyscope::viewer {

namespace {

std::string lower_extension(const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::string count_words(const analysis::Run& run, const LoadedClip& clip) {
  return std::to_string(run.keys.size()) + " key-frames of " + std::to_string(clip.frame_count());
}

}  // namespace

ExportFormat export_format(const std::string& path) {
  const std::string extension = lower_extension(path);
  if (extension == ".gltf" || extension == ".glb") return ExportFormat::Gltf;
  if (extension == ".bvh") return ExportFormat::Bvh;
  return ExportFormat::Json;
}

std::string export_keys(const ViewerState& state, const std::string& path, bool resample_bvh) {
  const LoadedClip* clip = state.clip();
  const analysis::Run* run = state.extraction().run.get();
  if (clip == nullptr || run == nullptr) throw std::runtime_error("no key-frames to export");
  switch (export_format(path)) {
    case ExportFormat::Gltf: {
      try {
        gltf::check_exportable(run->interpolation);
      } catch (const gltf::UnsupportedInterpolation& error) {
        throw std::runtime_error(std::string(error.what()) + ": pick slerp or cubic in the reconstruction panel");
      }
      gltf::ExportSettings settings;
      settings.interpolation = run->interpolation;
      settings.metres_per_unit = gltf::guessed_metres_per_unit(*clip);
      settings.generator = std::string("KeyScope ") + version();
      settings.animation_name = run->method;
      gltf::write_model(path, gltf::build_model(*clip, run->keys, settings));
      return count_words(*run, *clip) + " saved to " + path + " (glTF, sampler " +
             gltf::sampler_name(run->interpolation) + ")";
    }
    case ExportFormat::Bvh: {
      const analysis::BvhContent content =
          resample_bvh ? analysis::BvhContent::Resampled : analysis::BvhContent::KeyFramesOnly;
      // The frame numbers first: a BVH of key-frames alone means nothing without them, so when
      // they cannot be written the BVH is not either.
      nlohmann::json json = state.export_document();
      json["bvh"] = path;
      json["content"] = analysis::content_words(content);
      const std::string beside = analysis::keys_json_path(path);
      io::write_file_atomic(beside, analysis::json_text(json));
      analysis::write_run_bvh(path, *clip, *run, content);
      return count_words(*run, *clip) + " saved to " + path +
             (resample_bvh ? " (BVH, every frame resampled" : " (BVH, key-frames only") + "; frame numbers in " +
             beside + ")";
    }
    case ExportFormat::Json:
      break;
  }
  io::write_file_atomic(path, state.export_json());
  return count_words(*run, *clip) + " saved to " + path;
}

}  // namespace keyscope::viewer
