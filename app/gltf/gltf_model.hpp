#pragma once
// A clip and its key-frames as a glTF 2.0 model (`keyscope export`): the skeleton as a node
// hierarchy, one animation whose keys are the key-frames, so that a glTF player shows what
// KeyScope reconstructs from them (docs/cli.md, "export").
//
// - Nodes: one per BVH joint and End Site, in file order (node i is Clip::joints[i]), named after
//   the joint; an End Site without a name of its own is "EndSite_<parent>", as Assimp's BVH
//   importer names it. Rest translation = OFFSET, no rotation. The scene's nodes are the ROOTs.
// - One animation, per joint with rotation channels one rotation channel (quaternions from the
//   joint's own Euler order, extract::joint_quaternion) and per joint with position channels one
//   translation channel (OFFSET with the position channels, read as the clip reads them:
//   motion::local_translation). Times in seconds: frame k at k * Frame Time.
// - `--interp slerp`: sampler LINEAR at the key-frames (glTF's LINEAR is slerp for rotations and
//   lerp for translations, KeyScope's slerp reconstruction). A joint slerp cannot take (fewer than
//   three rotation channels: KeyScope interpolates its Euler angles linearly) gets its rotation at
//   every frame, so that the file still plays KeyScope's reconstruction.
// - `--interp cubic`: sampler CUBICSPLINE at the key-frames with extract::cubic_curves' values
//   and tangents (per second in glTF: per frame / Frame Time; translations in metres), the curve
//   KeyScope's cubic reconstruction evaluates. A joint without a rotation curve (fewer than three
//   rotation channels) gets its rotation at every frame, LINEAR, as under slerp.
// - `--interp linear` (Euler-linear) has no glTF sampler: refused (UnsupportedInterpolation).
// - Lengths in metres: file units times `metres_per_unit` (the clip's units guess, or --scale).

#include <tiny_gltf.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "analysis/loaded_clip.hpp"
#include "keyscope/base/motion_data.hpp"
#include "keyscope/extract/reconstruct.hpp"

namespace keyscope::gltf {

// An interpolation glTF has no sampler for. The message says which ones it takes.
class UnsupportedInterpolation : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct ExportSettings {
  extract::Interpolation interpolation = extract::Interpolation::Slerp;
  double metres_per_unit = 0.01;  // a positive number
  std::string generator = "KeyScope";  // asset.generator
  std::string animation_name;          // empty: "keys"
};

// Throws UnsupportedInterpolation, with a one-line message naming what is exported instead, for an
// interpolation that has no glTF sampler.
void check_exportable(extract::Interpolation interpolation);
// "LINEAR" (slerp) or "CUBICSPLINE" (cubic): the sampler of the key-frames.
const char* sampler_name(extract::Interpolation interpolation);

// The clip's units guess as metres per file unit (LoadedClip::units_to_cm / 100).
double guessed_metres_per_unit(const analysis::LoadedClip& clip);

// The model of the clip animated by `keys` (sorted, unique, inside the clip: the run's keys).
// Throws as check_exportable, std::invalid_argument for a clip without joints or
// frames, a bad key set or a scale that is not a positive number.
tinygltf::Model build_model(const analysis::LoadedClip& clip, const base::KeySet& keys, const ExportSettings& settings);

// The node names build_model gives, node i for Clip::joints[i].
std::vector<std::string> node_names(const motion::Clip& skeleton);

// True for a path ending in .glb (any case): binary glTF. Anything else is written as .gltf JSON
// with its buffer embedded as a data URI, one file either way.
bool is_binary_path(const std::filesystem::path& path);

// The file's bytes: GLB (JSON chunk and BIN chunk) when `binary`, else glTF JSON.
std::string serialize(const tinygltf::Model& model, bool binary);

// serialize() into `path` through io::write_file_atomic: the old file or the whole new one, never
// half a file. Throws io::FileWriteError.
void write_model(const std::filesystem::path& path, const tinygltf::Model& model);

}  // namespace keyscope::gltf
