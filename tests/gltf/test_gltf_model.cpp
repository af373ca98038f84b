// The glTF model of a clip (app/gltf) on a small hand-written BVH: the hierarchy and its names,
// rest translations in metres, the samplers' times and values against the joints' own Euler
// orders and position-channel readings, the per-frame rotation of a two-channel joint, the
// CUBICSPLINE layout, the refusal of linear, and the bytes of both file kinds.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "analysis/loaded_clip.hpp"
#include "gltf/gltf_model.hpp"
#include "keyscope/extract/cubic.hpp"
#include "keyscope/motion/bvh_reader.hpp"

namespace keyscope::gltf {
namespace {

// A root with six channels (rotation order Z X Y), a spine with three (Y X Z), an arm with two
// (X Z: slerp leaves it to linear Euler angles), an unnamed and a named End Site. The root's
// OFFSET is not zero on its position axes, so the two position-channel readings differ.
constexpr const char* kBvh = R"(HIERARCHY
ROOT Hips
{
  OFFSET 1 2 3
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT Spine
  {
    OFFSET 0 10 0
    CHANNELS 3 Yrotation Xrotation Zrotation
    End Site
    {
      OFFSET 0 5 0
    }
  }
  JOINT Arm
  {
    OFFSET 4 0 0
    CHANNELS 2 Xrotation Zrotation
    End Site Hand
    {
      OFFSET 3 0 0
    }
  }
}
MOTION
Frames: 5
Frame Time: 0.04
0 90 0  0 0 0  0 0 0  0 0
2 91 1  10 20 30  5 -5 15  10 20
4 92 2  20 40 60  10 -10 30  20 40
6 93 3  30 60 90  15 -15 45  30 60
8 94 4  40 80 120  20 -20 60  40 80
)";

std::shared_ptr<analysis::LoadedClip> small_clip(motion::PositionChannels reading = motion::PositionChannels::Replace) {
  motion::BvhReadResult read = motion::read_bvh(kBvh, "small.bvh");
  EXPECT_TRUE(read.ok());
  analysis::MotionReading how;
  how.position_channels = reading;
  how.euler_filter = false;
  return analysis::load_clip(std::move(*read.clip), how);
}

template <typename T>
std::vector<T> accessor_values(const tinygltf::Model& model, int index) {
  const tinygltf::Accessor& accessor = model.accessors[static_cast<std::size_t>(index)];
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
  const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
  std::vector<T> values(view.byteLength / sizeof(T));
  std::memcpy(values.data(), data.data() + view.byteOffset + accessor.byteOffset, view.byteLength);
  return values;
}

// The sampler of the channel animating `node`'s `path`, or null.
const tinygltf::AnimationSampler* sampler_of(const tinygltf::Model& model, int node, const std::string& path) {
  const tinygltf::Animation& animation = model.animations.at(0);
  for (const tinygltf::AnimationChannel& channel : animation.channels)
    if (channel.target_node == node && channel.target_path == path)
      return &animation.samplers[static_cast<std::size_t>(channel.sampler)];
  return nullptr;
}

Eigen::Quaterniond rotation_about(char axis, double degrees) {
  const Eigen::Vector3d unit = axis == 'X' ? Eigen::Vector3d::UnitX()
                               : axis == 'Y' ? Eigen::Vector3d::UnitY()
                                             : Eigen::Vector3d::UnitZ();
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * M_PI / 180.0, unit));
}

// The quaternion stored for key k (x, y, z, w), as the rotation it is (q and -q alike).
double angle_to(const std::vector<float>& values, std::size_t k, const Eigen::Quaterniond& expected) {
  const Eigen::Quaterniond q(values[4 * k + 3], values[4 * k], values[4 * k + 1], values[4 * k + 2]);
  return q.angularDistance(expected);
}

TEST(GltfModel, NodesAreTheJointsAndEndSitesInFileOrder) {
  const auto clip = small_clip();
  ExportSettings settings;
  settings.metres_per_unit = 0.01;
  const tinygltf::Model model = build_model(*clip, {0, 2, 4}, settings);
  ASSERT_EQ(model.nodes.size(), 5u);
  EXPECT_EQ(model.nodes[0].name, "Hips");
  EXPECT_EQ(model.nodes[1].name, "Spine");
  EXPECT_EQ(model.nodes[2].name, "EndSite_Spine");  // as Assimp's BVH importer names it
  EXPECT_EQ(model.nodes[3].name, "Arm");
  EXPECT_EQ(model.nodes[4].name, "Hand");  // the End Site's own name
  EXPECT_EQ(model.nodes[0].children, (std::vector<int>{1, 3}));
  EXPECT_EQ(model.nodes[1].children, (std::vector<int>{2}));
  EXPECT_EQ(model.nodes[3].children, (std::vector<int>{4}));
  ASSERT_EQ(model.scenes.size(), 1u);
  EXPECT_EQ(model.scenes[0].nodes, (std::vector<int>{0}));
  EXPECT_EQ(model.defaultScene, 0);
  // Rest translations: OFFSET in metres, no rotation.
  EXPECT_EQ(model.nodes[0].translation, (std::vector<double>{0.01, 0.02, 0.03}));
  EXPECT_DOUBLE_EQ(model.nodes[1].translation[1], 0.1);
  EXPECT_DOUBLE_EQ(model.nodes[4].translation[0], 0.03);
  for (const tinygltf::Node& node : model.nodes) EXPECT_TRUE(node.rotation.empty());
  EXPECT_EQ(model.asset.version, "2.0");
}

TEST(GltfModel, SlerpKeysAreLinearSamplersAtTheKeyTimes) {
  const auto clip = small_clip();
  const base::KeySet keys{0, 3, 4};
  const tinygltf::Model model = build_model(*clip, keys, ExportSettings{});
  ASSERT_EQ(model.animations.size(), 1u);
  EXPECT_EQ(model.animations[0].extras.Get("keyscope_key_frames").ArrayLen(), 3u);

  const tinygltf::AnimationSampler* spine = sampler_of(model, 1, "rotation");
  ASSERT_NE(spine, nullptr);
  EXPECT_EQ(spine->interpolation, "LINEAR");
  const std::vector<float> times = accessor_values<float>(model, spine->input);
  ASSERT_EQ(times.size(), 3u);
  EXPECT_FLOAT_EQ(times[0], 0.0f);
  EXPECT_FLOAT_EQ(times[1], 0.12f);  // frame 3 at 0.04 s
  EXPECT_FLOAT_EQ(times[2], 0.16f);
  EXPECT_EQ(model.accessors[static_cast<std::size_t>(spine->input)].maxValues, (std::vector<double>{0.16f}));
  // Spine's CHANNELS line is Y X Z: R = Ry * Rx * Rz, frame 3 holds 15 -15 45.
  const std::vector<float> spine_values = accessor_values<float>(model, spine->output);
  ASSERT_EQ(spine_values.size(), 12u);
  EXPECT_LT(angle_to(spine_values, 1, rotation_about('Y', 15) * rotation_about('X', -15) * rotation_about('Z', 45)),
            1e-6);
  // The root's order is Z X Y: frame 4 holds 40 80 120.
  const std::vector<float> hips =
      accessor_values<float>(model, sampler_of(model, 0, "rotation")->output);
  EXPECT_LT(angle_to(hips, 2, rotation_about('Z', 40) * rotation_about('X', 80) * rotation_about('Y', 120)), 1e-6);
  // Neighbouring keys' quaternions on the same side (no sign flip between them).
  for (std::size_t k = 1; k < 3; ++k) {
    double dot = 0.0;
    for (std::size_t c = 0; c < 4; ++c) dot += hips[4 * k + c] * hips[4 * (k - 1) + c];
    EXPECT_GE(dot, 0.0) << "key " << k;
  }
  // No translation channel on joints without position channels.
  EXPECT_EQ(sampler_of(model, 1, "translation"), nullptr);
  EXPECT_EQ(sampler_of(model, 2, "rotation"), nullptr);  // End Sites have no channels
}

TEST(GltfModel, TwoRotationChannelsAreSampledAtEveryFrame) {
  // Slerp interpolates Arm's X Z angles linearly (no quaternion curve): the file carries every
  // frame of that reconstruction, LINEAR, so it plays what KeyScope reconstructs.
  const auto clip = small_clip();
  const base::KeySet keys{0, 4};
  const tinygltf::Model model = build_model(*clip, keys, ExportSettings{});
  const tinygltf::AnimationSampler* arm = sampler_of(model, 3, "rotation");
  ASSERT_NE(arm, nullptr);
  EXPECT_EQ(arm->interpolation, "LINEAR");
  EXPECT_EQ(model.accessors[static_cast<std::size_t>(arm->input)].count, 5u);
  const std::vector<float> values = accessor_values<float>(model, arm->output);
  // Frame 2, halfway: Euler-linear gives X 20, Z 40 (the original's own row here, R = Rx * Rz).
  EXPECT_LT(angle_to(values, 2, rotation_about('X', 20) * rotation_about('Z', 40)), 1e-6);
}

TEST(GltfModel, TranslationsFollowThePositionChannelReading) {
  const base::KeySet keys{0, 4};
  ExportSettings settings;
  settings.metres_per_unit = 0.5;
  // Replace: the channels are the translation (frame 4: 8 94 4).
  const tinygltf::Model replace = build_model(*small_clip(motion::PositionChannels::Replace), keys, settings);
  const tinygltf::AnimationSampler* root = sampler_of(replace, 0, "translation");
  ASSERT_NE(root, nullptr);
  std::vector<float> values = accessor_values<float>(replace, root->output);
  ASSERT_EQ(values.size(), 6u);
  EXPECT_FLOAT_EQ(values[3], 4.0f);
  EXPECT_FLOAT_EQ(values[4], 47.0f);
  EXPECT_FLOAT_EQ(values[5], 2.0f);
  // Add: OFFSET (1 2 3) plus the channels.
  const tinygltf::Model add = build_model(*small_clip(motion::PositionChannels::Add), keys, settings);
  values = accessor_values<float>(add, sampler_of(add, 0, "translation")->output);
  EXPECT_FLOAT_EQ(values[3], 4.5f);
  EXPECT_FLOAT_EQ(values[4], 48.0f);
  EXPECT_FLOAT_EQ(values[5], 3.5f);
}

TEST(GltfModel, CubicSamplersHoldTangentsPerSecond) {
  const auto clip = small_clip();
  const base::KeySet keys{0, 2, 4};
  ExportSettings settings;
  settings.interpolation = extract::Interpolation::Cubic;
  settings.metres_per_unit = 0.01;
  const tinygltf::Model model = build_model(*clip, keys, settings);
  const std::vector<extract::JointCurve> curves = extract::cubic_curves(clip->motion, keys);

  const tinygltf::AnimationSampler* spine = sampler_of(model, 1, "rotation");
  ASSERT_NE(spine, nullptr);
  EXPECT_EQ(spine->interpolation, "CUBICSPLINE");
  EXPECT_EQ(model.accessors[static_cast<std::size_t>(spine->input)].count, 3u);
  const std::vector<float> rotation = accessor_values<float>(model, spine->output);
  ASSERT_EQ(rotation.size(), 3u * 3u * 4u);  // per key: in-tangent, value, out-tangent
  const extract::JointCurve& curve = curves[1];
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t c = 0; c < 4; ++c) {
      const auto row = static_cast<Eigen::Index>(k);
      const auto column = static_cast<Eigen::Index>(c);
      EXPECT_FLOAT_EQ(rotation[12 * k + c], static_cast<float>(curve.rotation_in(row, column) / 0.04));
      EXPECT_FLOAT_EQ(rotation[12 * k + 4 + c], static_cast<float>(curve.rotation(row, column)));
      EXPECT_FLOAT_EQ(rotation[12 * k + 8 + c], static_cast<float>(curve.rotation_out(row, column) / 0.04));
    }
  // Translation: values in metres, tangents in metres per second.
  const tinygltf::AnimationSampler* root = sampler_of(model, 0, "translation");
  ASSERT_NE(root, nullptr);
  EXPECT_EQ(root->interpolation, "CUBICSPLINE");
  const std::vector<float> translation = accessor_values<float>(model, root->output);
  ASSERT_EQ(translation.size(), 3u * 3u * 3u);
  EXPECT_FLOAT_EQ(translation[9 + 3 + 1], 0.92f);  // key 1 (frame 2): Yposition 92
  EXPECT_FLOAT_EQ(translation[9 + 6 + 0], static_cast<float>(curves[0].translation_out(1, 0) * 0.01 / 0.04));
  // The two-channel arm: every frame, LINEAR, as under slerp.
  const tinygltf::AnimationSampler* arm = sampler_of(model, 3, "rotation");
  ASSERT_NE(arm, nullptr);
  EXPECT_EQ(arm->interpolation, "LINEAR");
  EXPECT_EQ(model.accessors[static_cast<std::size_t>(arm->input)].count, 5u);
}

TEST(GltfModel, LinearHasNoSamplerAndIsRefused) {
  const auto clip = small_clip();
  ExportSettings settings;
  settings.interpolation = extract::Interpolation::Linear;
  try {
    (void)build_model(*clip, {0, 4}, settings);
    FAIL() << "linear was exported";
  } catch (const UnsupportedInterpolation& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("slerp"), std::string::npos) << message;
    EXPECT_NE(message.find("cubic"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_NO_THROW(check_exportable(extract::Interpolation::Slerp));
  EXPECT_NO_THROW(check_exportable(extract::Interpolation::Cubic));
}

TEST(GltfModel, BadInputIsRefused) {
  const auto clip = small_clip();
  ExportSettings settings;
  EXPECT_THROW((void)build_model(*clip, {3, 1}, settings), std::invalid_argument);
  EXPECT_THROW((void)build_model(*clip, {0, 5}, settings), std::invalid_argument);
  settings.metres_per_unit = 0.0;
  EXPECT_THROW((void)build_model(*clip, {0, 4}, settings), std::invalid_argument);
}

TEST(GltfModel, BinaryAndJsonBytesReadBack) {
  const auto clip = small_clip();
  const tinygltf::Model model = build_model(*clip, {0, 2, 4}, ExportSettings{});
  EXPECT_TRUE(is_binary_path("clip.glb"));
  EXPECT_TRUE(is_binary_path("CLIP.GLB"));
  EXPECT_FALSE(is_binary_path("clip.gltf"));

  const std::string glb = serialize(model, true);
  ASSERT_GE(glb.size(), 12u);
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  std::uint32_t version = 0, length = 0;
  std::memcpy(&version, glb.data() + 4, 4);
  std::memcpy(&length, glb.data() + 8, 4);
  EXPECT_EQ(version, 2u);
  EXPECT_EQ(length, glb.size());
  const std::string json = serialize(model, false);
  EXPECT_NE(json.find("data:application/octet-stream;base64,"), std::string::npos);  // one file

  tinygltf::TinyGLTF reader;
  for (const bool binary : {true, false}) {
    tinygltf::Model back;
    std::string error, warning;
    const std::string& bytes = binary ? glb : json;
    const bool ok = binary ? reader.LoadBinaryFromMemory(&back, &error, &warning,
                                                         reinterpret_cast<const unsigned char*>(bytes.data()),
                                                         static_cast<unsigned int>(bytes.size()))
                           : reader.LoadASCIIFromString(&back, &error, &warning, bytes.data(),
                                                        static_cast<unsigned int>(bytes.size()), "");
    ASSERT_TRUE(ok) << error;
    EXPECT_EQ(back.nodes.size(), model.nodes.size());
    EXPECT_EQ(back.animations.at(0).channels.size(), model.animations.at(0).channels.size());
    EXPECT_EQ(back.buffers.at(0).data, model.buffers.at(0).data);
  }

  // write_model: the bytes serialize gives, by the path's kind.
  const std::filesystem::path path = std::filesystem::path(KEYSCOPE_BINARY_DIR) / "gltf_model_test.glb";
  write_model(path, model);
  std::ifstream in(path, std::ios::binary);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()), glb);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace keyscope::gltf
