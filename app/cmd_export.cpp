// `keyscope export FILE.bvh --out CLIP.gltf|CLIP.glb [--method M] [--keys N | --max-error TOL]
// [--interp slerp] [--scale S] [...extract's options]`: the clip's skeleton and its key-frames as
// a glTF 2.0 animation (app/gltf/gltf_model.hpp says what the file holds).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "analysis/errors.hpp"
#include "analysis/run.hpp"
#include "cli_common.hpp"
#include "commands.hpp"
#include "extract_support.hpp"
#include "gltf/gltf_model.hpp"
#include "keyscope/extract/words.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/motion/version.hpp"
#include "methods_support.hpp"

namespace keyscope::cli {
namespace {

struct ExportCommand {
  std::string path;
  std::string out;
  double scale = 0.0;  // metres per file unit; 0: the clip's units guess
  KeyChoice choice;
  MotionOptions motion;
  ExtractOptions options;
  int threads = 0;  // --threads (0: every core)
};

}  // namespace

void register_export(CLI::App& app) {
  auto command = std::make_shared<ExportCommand>();
  // glTF's LINEAR sampler is slerp for rotations: export's reconstruction unless told otherwise.
  command->options.interp = std::string(extract::to_string(extract::Interpolation::Slerp));
  CLI::App* sub = app.add_subcommand(
      "export", "Write a clip's skeleton and key-frames as a glTF 2.0 animation (.gltf or .glb)");
  sub->add_option("FILE", command->path, "BVH file")->required();
  sub->add_option("--out", command->out,
                  "the file to write (atomically): CLIP.glb binary glTF, any other name glTF JSON with its buffer "
                  "embedded")
      ->required();
  sub->add_option("--scale", command->scale,
                  "metres per file unit (default: the clip's units guess, as `keyscope info` prints it)")
      ->check(CLI::PositiveNumber);
  add_key_choice_options(*sub, command->choice);
  add_motion_options(*sub, command->motion);
  add_extract_options(*sub, command->options);
  add_threads_option(*sub, command->threads);
  sub->get_option("--interp")
      ->description(
          "the keys' interpolation and glTF sampler: slerp (the default here; sampler LINEAR: quaternion slerp, "
          "linear translations) or cubic (sampler CUBICSPLINE with the fitted tangents). linear (Euler angles one "
          "by one) has no glTF sampler and is refused");
  sub->callback([command] {
    // Refused before anything is read: the answer depends on the flag alone.
    extract::Interpolation interpolation{};
    if (extract::parse(command->options.interp, interpolation)) {
      try {
        gltf::check_exportable(interpolation);
      } catch (const gltf::UnsupportedInterpolation& error) {
        throw analysis::InputError(error.what());
      }
    }
    const std::shared_ptr<analysis::LoadedClip> clip = read_clip(command->path, command->motion);
    const analysis::RunOptions run_options = threads_for(*clip, command->threads);
    analysis::Request request = request_from(command->options, *clip);
    apply_choice(request, command->choice);
    gltf::ExportSettings settings;
    settings.interpolation = request.interpolation;
    settings.metres_per_unit = command->scale > 0.0 ? command->scale : gltf::guessed_metres_per_unit(*clip);
    settings.generator = std::string("KeyScope ") + version();
    const analysis::Run run = analysis::run(*clip, request, nullptr, run_options);
    settings.animation_name = run.method;
    tinygltf::Model model;
    try {
      model = gltf::build_model(*clip, run.keys, settings);
    } catch (const std::invalid_argument& error) {
      throw analysis::InputError(command->path + ": " + error.what());
    }
    write_or_exit(command->out, [&] { gltf::write_model(command->out, model); });
    std::printf("%s: %zu nodes, %zu key-frames of %d (method %s, %s, sampler %s), %.4g m per file unit\n",
                command->out.c_str(), model.nodes.size(), run.keys.size(), clip->frame_count(), run.method.c_str(),
                std::string(extract::to_string(run.interpolation)).c_str(), gltf::sampler_name(run.interpolation),
                settings.metres_per_unit);
  });
}

}  // namespace keyscope::cli
