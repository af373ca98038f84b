#include "gltf/gltf_model.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "keyscope/extract/cubic.hpp"
#include "keyscope/extract/rotation.hpp"
#include "keyscope/io/atomic_file.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace keyscope::gltf {
namespace {

// glTF's numbers: component types and accessor types as the specification spells them.
constexpr int kFloat = TINYGLTF_COMPONENT_TYPE_FLOAT;

// The one buffer every accessor reads, each through a buffer view of its own.
class BufferBuilder {
 public:
  explicit BufferBuilder(tinygltf::Model& model) : model_(model) {
    model_.buffers.emplace_back();
  }

  // An accessor of `count` elements of `type` (TINYGLTF_TYPE_SCALAR, VEC3, VEC4) over `values`
  // (count x components floats). `with_bounds`: min and max per component (a sampler's input
  // must have them).
  int add(const std::vector<float>& values, int type, bool with_bounds) {
    const int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(type));
    const std::size_t count = values.size() / static_cast<std::size_t>(components);
    std::vector<unsigned char>& data = model_.buffers[0].data;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = data.size();  // floats only: every offset stays a multiple of 4
    view.byteLength = values.size() * sizeof(float);
    data.resize(data.size() + view.byteLength);
    std::memcpy(data.data() + view.byteOffset, values.data(), view.byteLength);
    model_.bufferViews.push_back(view);

    tinygltf::Accessor accessor;
    accessor.bufferView = static_cast<int>(model_.bufferViews.size()) - 1;
    accessor.componentType = kFloat;
    accessor.type = type;
    accessor.count = count;
    if (with_bounds && count > 0) {
      accessor.minValues.assign(static_cast<std::size_t>(components), values[0]);
      accessor.maxValues.assign(static_cast<std::size_t>(components), values[0]);
      for (std::size_t i = 0; i < values.size(); ++i) {
        const std::size_t c = i % static_cast<std::size_t>(components);
        accessor.minValues[c] = std::min(accessor.minValues[c], static_cast<double>(values[i]));
        accessor.maxValues[c] = std::max(accessor.maxValues[c], static_cast<double>(values[i]));
      }
    }
    model_.accessors.push_back(accessor);
    return static_cast<int>(model_.accessors.size()) - 1;
  }

 private:
  tinygltf::Model& model_;
};

// A joint whose rotation KeyScope's slerp interpolates as a quaternion: three rotation channels
// (a BVH joint names each axis once, clip.hpp). With fewer, extract::reconstruct interpolates the
// Euler angles linearly, which no glTF sampler reproduces between keys.
bool slerp_capable(const base::JointChannels& joint) { return joint.rotation_count == 3; }

bool has_position_channels(const base::JointChannels& joint) {
  return std::any_of(joint.position_column.begin(), joint.position_column.end(), [](int c) { return c >= 0; });
}

// The rotations of one joint at the given frames of `channels`, as x, y, z, w floats with the sign
// of each quaternion chosen nearest the previous one, so that any slerp (shortest arc or not)
// between neighbours turns the same way as Eigen's.
std::vector<float> rotations_at(const base::JointChannels& joint, const base::ChannelMatrix& channels,
                                const std::vector<int>& frames) {
  std::vector<float> out;
  out.reserve(frames.size() * 4);
  Eigen::Vector4d previous = Eigen::Vector4d::Zero();
  for (const int f : frames) {
    Eigen::Vector4d q = extract::joint_quaternion(joint, channels.row(f).data()).normalized().coeffs();
    if (q.dot(previous) < 0.0) q = -q;
    previous = q;
    for (int c = 0; c < 4; ++c) out.push_back(static_cast<float>(q[c]));
  }
  return out;
}

// The local translations of one joint at the given frames, in metres.
std::vector<float> translations_at(const motion::Joint& joint, motion::PositionChannels reading,
                                   const base::ChannelMatrix& channels, const std::vector<int>& frames,
                                   double metres_per_unit) {
  std::vector<float> out;
  out.reserve(frames.size() * 3);
  for (const int f : frames) {
    const std::span<const double> row(channels.row(f).data(), static_cast<std::size_t>(channels.cols()));
    const Eigen::Vector3d t = motion::local_translation(joint, row, reading) * metres_per_unit;
    for (int c = 0; c < 3; ++c) out.push_back(static_cast<float>(t[c]));
  }
  return out;
}

// A CUBICSPLINE sampler's output: per key its in-tangent, value and out-tangent (glTF's order).
// `values` and the tangents are keys x N; the tangents, per frame in KeyScope, are per second in
// glTF (t_d in the specification's Hermite is the segment's length in seconds): divided by the
// frame time. `offset` is added to the values, everything is multiplied by `scale`.
template <int N>
std::vector<float> cubic_output(const Eigen::Matrix<double, Eigen::Dynamic, N>& values,
                                const Eigen::Matrix<double, Eigen::Dynamic, N>& in,
                                const Eigen::Matrix<double, Eigen::Dynamic, N>& out, double frame_time,
                                const Eigen::Matrix<double, 1, N>& offset, double scale) {
  std::vector<float> result;
  result.reserve(static_cast<std::size_t>(values.rows()) * 3 * N);
  const double tangent_scale = scale / frame_time;
  for (Eigen::Index k = 0; k < values.rows(); ++k) {
    for (int c = 0; c < N; ++c) result.push_back(static_cast<float>(in(k, c) * tangent_scale));
    for (int c = 0; c < N; ++c) result.push_back(static_cast<float>((values(k, c) + offset[c]) * scale));
    for (int c = 0; c < N; ++c) result.push_back(static_cast<float>(out(k, c) * tangent_scale));
  }
  return result;
}

std::vector<float> times_of(const std::vector<int>& frames, double frame_time) {
  std::vector<float> out;
  out.reserve(frames.size());
  for (const int f : frames) out.push_back(static_cast<float>(f * frame_time));
  return out;
}

int add_channel(tinygltf::Animation& animation, int input, int output, const char* interpolation, int node,
                const char* path) {
  tinygltf::AnimationSampler sampler;
  sampler.input = input;
  sampler.output = output;
  sampler.interpolation = interpolation;
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
  channel.target_node = node;
  channel.target_path = path;
  animation.channels.push_back(channel);
  return channel.sampler;
}

}  // namespace

double guessed_metres_per_unit(const analysis::LoadedClip& clip) { return clip.units_to_cm / 100.0; }

std::vector<std::string> node_names(const motion::Clip& skeleton) {
  std::vector<std::string> names;
  names.reserve(skeleton.joints.size());
  for (const motion::Joint& joint : skeleton.joints) {
    if (!joint.name.empty() || !joint.is_end_site || joint.parent < 0)
      names.push_back(joint.name);
    else
      names.push_back("EndSite_" + skeleton.joints[static_cast<std::size_t>(joint.parent)].name);
  }
  return names;
}

void check_exportable(extract::Interpolation interpolation) {
  if (interpolation == extract::Interpolation::Linear)
    throw UnsupportedInterpolation(
        "--interp linear (Euler angles interpolated one by one) has no glTF sampler; export with --interp slerp "
        "(sampler LINEAR) or --interp cubic (sampler CUBICSPLINE)");
  if (interpolation != extract::Interpolation::Slerp && interpolation != extract::Interpolation::Cubic)
    throw UnsupportedInterpolation("--interp " + std::string(extract::to_string(interpolation)) +
                                   " is not exported; export with --interp slerp or --interp cubic");
}

const char* sampler_name(extract::Interpolation interpolation) {
  return interpolation == extract::Interpolation::Cubic ? "CUBICSPLINE" : "LINEAR";
}

tinygltf::Model build_model(const analysis::LoadedClip& clip, const base::KeySet& keys, const ExportSettings& settings) {
  check_exportable(settings.interpolation);
  if (!clip.has_skeleton()) throw std::invalid_argument("the clip has no joints to export");
  if (clip.frame_count() == 0) throw std::invalid_argument("the clip has no frames to export");
  if (!(settings.metres_per_unit > 0.0) || !std::isfinite(settings.metres_per_unit))
    throw std::invalid_argument("the scale must be a positive number of metres per file unit");
  extract::check_key_set(keys, clip.frame_count());

  const motion::Clip& skeleton = clip.skeleton;
  const double scale = settings.metres_per_unit;
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = settings.generator;

  // The hierarchy at rest: node i is joint i.
  const std::vector<std::string> names = node_names(skeleton);
  for (std::size_t i = 0; i < skeleton.joints.size(); ++i) {
    const motion::Joint& joint = skeleton.joints[i];
    tinygltf::Node node;
    node.name = names[i];
    const Eigen::Vector3d rest = joint.offset * scale;
    node.translation = {rest.x(), rest.y(), rest.z()};
    model.nodes.push_back(std::move(node));
  }
  tinygltf::Scene scene;
  scene.name = clip.name;
  for (std::size_t i = 0; i < skeleton.joints.size(); ++i) {
    const int parent = skeleton.joints[i].parent;
    if (parent < 0)
      scene.nodes.push_back(static_cast<int>(i));
    else
      model.nodes[static_cast<std::size_t>(parent)].children.push_back(static_cast<int>(i));
  }
  model.scenes.push_back(std::move(scene));
  model.defaultScene = 0;

  // The reconstruction holds the keys' rows exactly and, for the joints slerp leaves to linear
  // Euler angles, the rows a per-frame sampler needs.
  const base::ChannelMatrix rebuilt = extract::reconstruct(clip.motion, keys, settings.interpolation);
  std::vector<int> every_frame(static_cast<std::size_t>(clip.frame_count()));
  for (int f = 0; f < clip.frame_count(); ++f) every_frame[static_cast<std::size_t>(f)] = f;

  BufferBuilder buffer(model);
  tinygltf::Animation animation;
  animation.name = settings.animation_name.empty() ? std::string("keys") : settings.animation_name;
  const int key_times = buffer.add(times_of(keys, clip.motion.frame_time), TINYGLTF_TYPE_SCALAR, true);
  int frame_times = -1;  // made when a joint needs it
  const bool cubic = settings.interpolation == extract::Interpolation::Cubic;
  // Cubic: the curves KeyScope reconstructs with, one per joint in joint order.
  const std::vector<extract::JointCurve> curves =
      cubic ? extract::cubic_curves(clip.motion, keys) : std::vector<extract::JointCurve>{};
  const double frame_time = clip.motion.frame_time;
  for (std::size_t j = 0; j < clip.motion.joints.size(); ++j) {
    const base::JointChannels& channels = clip.motion.joints[j];
    // The point (node) of motion joint j: joints and end sites interleave in file order.
    const auto point = std::find(clip.point_joint.begin(), clip.point_joint.end(), static_cast<int>(j));
    const int node = static_cast<int>(point - clip.point_joint.begin());
    if (channels.has_rotation()) {
      if (cubic && extract::has_rotation_curve(channels)) {
        const extract::JointCurve& curve = curves[j];
        add_channel(animation, key_times,
                    buffer.add(cubic_output<4>(curve.rotation, curve.rotation_in, curve.rotation_out, frame_time,
                                               Eigen::Matrix<double, 1, 4>::Zero(), 1.0),
                               TINYGLTF_TYPE_VEC4, false),
                    "CUBICSPLINE", node, "rotation");
      } else if (!cubic && slerp_capable(channels)) {
        add_channel(animation, key_times, buffer.add(rotations_at(channels, rebuilt, keys), TINYGLTF_TYPE_VEC4, false),
                    "LINEAR", node, "rotation");
      } else {
        if (frame_times < 0)
          frame_times = buffer.add(times_of(every_frame, clip.motion.frame_time), TINYGLTF_TYPE_SCALAR, true);
        add_channel(animation, frame_times,
                    buffer.add(rotations_at(channels, rebuilt, every_frame), TINYGLTF_TYPE_VEC4, false), "LINEAR", node,
                    "rotation");
      }
    }
    if (has_position_channels(channels)) {
      const motion::Joint& joint = skeleton.joints[static_cast<std::size_t>(node)];
      if (cubic) {
        // The curve holds the position channels (0 on an axis without one); the rest of the
        // translation is the part of OFFSET the clip's reading keeps, constant in time.
        const extract::JointCurve& curve = curves[j];
        const Eigen::Matrix<double, 1, 3> kept = motion::kept_offset(joint, skeleton.position_channels).transpose();
        add_channel(animation, key_times,
                    buffer.add(cubic_output<3>(curve.translation, curve.translation_in, curve.translation_out,
                                               frame_time, kept, scale),
                               TINYGLTF_TYPE_VEC3, false),
                    "CUBICSPLINE", node, "translation");
        continue;
      }
      add_channel(animation, key_times,
                  buffer.add(translations_at(joint, skeleton.position_channels, rebuilt, keys, scale),
                             TINYGLTF_TYPE_VEC3, false),
                  "LINEAR", node, "translation");
    }
  }
  // The source frame of every key, for a reader that wants KeyScope's numbering back.
  tinygltf::Value::Array frames;
  for (const int k : keys) frames.emplace_back(k);
  tinygltf::Value::Object extras;
  extras["keyscope_key_frames"] = tinygltf::Value(std::move(frames));
  animation.extras = tinygltf::Value(std::move(extras));
  if (!animation.channels.empty()) model.animations.push_back(std::move(animation));
  model.buffers[0].name = "animation";
  return model;
}

bool is_binary_path(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".glb";
}

std::string serialize(const tinygltf::Model& model, bool binary) {
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary))
    throw std::runtime_error("tinygltf could not serialise the model");
  return out.str();
}

void write_model(const std::filesystem::path& path, const tinygltf::Model& model) {
  io::write_file_atomic(path, serialize(model, is_binary_path(path)));
}

}  // namespace keyscope::gltf
