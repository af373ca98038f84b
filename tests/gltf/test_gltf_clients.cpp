// `keyscope export` on real clips (the CMU clips; the Bandai Namco corpus where it is), read by
// three other programs:
// - the Khronos glTF validator (npm gltf-validator): 0 errors and 0 warnings;
// - Assimp's glTF 2.0 importer, its keys sampled with Assimp's own interpolation
//   (aiQuaternion::Interpolate, lerp) at every frame: KeyScope's own slerp reconstruction, world
//   positions within 1e-4 of the skeleton's extent. Assimp 5.2 reads a CUBICSPLINE sampler's key
//   values and drops its tangents (glTF2Importer.cpp), so under cubic it checks the key times and
//   the pose at every key;
// - three.js (npm three): GLTFLoader and an AnimationMixer under node, every frame, same bound,
//   slerp and cubic (its CUBICSPLINE interpolant evaluates the tangents).
// The npm packages are pinned in tests/gltf/js/package.json and package-lock.json and installed
// there by scripts/setup.sh (npm ci). Without node the node checks skip, saying so.
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "../app/cli_run.hpp"
#include "../bandai_namco.hpp"
#include "analysis/run.hpp"
#include "gltf/gltf_model.hpp"
#include "keyscope/extract/reconstruct.hpp"
#include "keyscope/motion/forward_kinematics.hpp"

namespace keyscope::gltf {
namespace {

namespace fs = std::filesystem;

struct ExportCase {
  fs::path clip;
  extract::Interpolation interpolation;
  const char* extension;  // ".glb" or ".gltf"
};

std::string case_name(const ExportCase& c) {
  std::string name = c.clip.stem().string() + "_" + std::string(extract::to_string(c.interpolation)) + "_" +
                     (std::string(c.extension) == ".glb" ? "glb" : "gltf");
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

// One export and what KeyScope reconstructs from its keys, in metres.
struct Exported {
  fs::path file;
  std::shared_ptr<analysis::LoadedClip> clip;
  base::KeySet keys;
  double metres_per_unit = 0.0;
  motion::PositionMatrix reference;  // frames x 3 points, metres
  double extent = 0.0;               // the rest skeleton's box diagonal, metres
  std::vector<std::string> names;    // node i's name
};

Exported export_clip(const ExportCase& c) {
  Exported e;
  const fs::path folder = fs::path(KEYSCOPE_BINARY_DIR) / "gltf_exports";
  fs::create_directories(folder);
  e.file = folder / (case_name(c) + c.extension);
  const std::string interp(extract::to_string(c.interpolation));
  const test::CliRun run =
      test::run_keyscope("export '" + c.clip.string() + "' --out '" + e.file.string() + "' --interp " + interp, true);
  EXPECT_EQ(run.code, 0) << run.out;

  e.clip = analysis::read_clip(c.clip.string(), analysis::MotionReading{});
  analysis::Request request;
  request.interpolation = c.interpolation;
  e.keys = analysis::run(*e.clip, request).keys;  // export's defaults: ISODATA at its own count
  // The file's own record of its keys: the same frames.
  tinygltf::TinyGLTF reader;
  tinygltf::Model model;
  std::string error, warning;
  const bool read = std::string(c.extension) == ".glb"
                        ? reader.LoadBinaryFromFile(&model, &error, &warning, e.file.string())
                        : reader.LoadASCIIFromFile(&model, &error, &warning, e.file.string());
  EXPECT_TRUE(read) << error;
  if (read && !model.animations.empty()) {
    const tinygltf::Value& frames = model.animations[0].extras.Get("keyscope_key_frames");
    base::KeySet recorded;
    for (std::size_t k = 0; k < frames.ArrayLen(); ++k) recorded.push_back(frames.Get(static_cast<int>(k)).GetNumberAsInt());
    EXPECT_EQ(recorded, e.keys);
  }
  e.metres_per_unit = guessed_metres_per_unit(*e.clip);
  e.reference = analysis::positions_of(*e.clip, extract::reconstruct(e.clip->motion, e.keys, c.interpolation)) *
                e.metres_per_unit;
  const std::vector<Eigen::Vector3d> rest = motion::rest_positions(e.clip->skeleton);
  Eigen::Vector3d low = rest.front(), high = rest.front();
  for (const Eigen::Vector3d& p : rest) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  e.extent = (high - low).norm() * e.metres_per_unit;
  e.names = node_names(e.clip->skeleton);
  return e;
}

// The largest distance between the positions `positions_at(frame)` gives (one per node) and the
// reference, over `frames`.
template <typename PositionsAt>
double largest_error(const Exported& e, const std::vector<int>& frames, PositionsAt&& positions_at) {
  double worst = 0.0;
  for (const int f : frames) {
    const std::vector<Eigen::Vector3d> positions = positions_at(f);
    for (int n = 0; n < e.clip->point_count(); ++n) {
      const Eigen::Vector3d expected = e.reference.row(f).segment<3>(3 * n).transpose();
      worst = std::max(worst, (positions[static_cast<std::size_t>(n)] - expected).norm());
    }
  }
  return worst;
}

std::vector<int> every_frame(const Exported& e) {
  std::vector<int> frames(static_cast<std::size_t>(e.clip->frame_count()));
  for (int f = 0; f < e.clip->frame_count(); ++f) frames[static_cast<std::size_t>(f)] = f;
  return frames;
}

std::string node_program() { return KEYSCOPE_NODE; }

// Skips (without node) or fails (node without the pinned packages) before a node check.
#define REQUIRE_NODE_PACKAGES()                                                                                  \
  if (node_program().empty())                                                                                    \
    GTEST_SKIP() << "node not found (scripts/packages.txt installs nodejs and npm): the validator and three.js " \
                    "checks need it";                                                                            \
  ASSERT_TRUE(fs::exists(fs::path(KEYSCOPE_GLTF_JS_DIR) / "node_modules" / "three") &&                         \
              fs::exists(fs::path(KEYSCOPE_GLTF_JS_DIR) / "node_modules" / "gltf-validator"))                  \
      << "the pinned npm packages are not installed: run scripts/setup.sh (npm ci in " KEYSCOPE_GLTF_JS_DIR ")"

class GltfClients : public testing::TestWithParam<ExportCase> {};

TEST_P(GltfClients, KhronosValidatorFindsNoErrorAndNoWarning) {
  REQUIRE_NODE_PACKAGES();
  const Exported e = export_clip(GetParam());
  const test::CliRun run = test::run_shell(node_program() + " '" KEYSCOPE_GLTF_JS_DIR "/validate.mjs' '" +
                                           e.file.string() + "' 2>&1");
  EXPECT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find(": 0 errors, 0 warnings,"), std::string::npos) << run.out;
}

// Assimp's reading of the file: node world positions at time `seconds`, sampling every channel
// with Assimp's interpolation, by KeyScope's node index (matched by name).
class AssimpPlayer {
 public:
  explicit AssimpPlayer(const fs::path& file, const std::vector<std::string>& names) {
    scene_ = importer_.ReadFile(file.string(), 0);
    if (scene_ == nullptr) return;
    for (std::size_t i = 0; i < names.size(); ++i) index_[names[i]] = static_cast<int>(i);
    if (scene_->mNumAnimations > 0) {
      animation_ = scene_->mAnimations[0];
      for (unsigned c = 0; c < animation_->mNumChannels; ++c)
        channels_[animation_->mChannels[c]->mNodeName.C_Str()] = animation_->mChannels[c];
    }
  }
  const char* error() const { return importer_.GetErrorString(); }
  bool ok() const { return scene_ != nullptr; }
  const aiAnimation* animation() const { return animation_; }
  const aiNodeAnim* channel(const std::string& name) const {
    const auto it = channels_.find(name);
    return it == channels_.end() ? nullptr : it->second;
  }

  std::vector<Eigen::Vector3d> positions(double seconds, std::size_t count) const {
    std::vector<Eigen::Vector3d> out(count, Eigen::Vector3d::Constant(std::nan("")));
    const double ticks = seconds * animation_->mTicksPerSecond;
    walk(scene_->mRootNode, aiMatrix4x4(), ticks, out);
    return out;
  }

 private:
  template <typename Key>
  static std::size_t segment(const Key* keys, unsigned count, double ticks) {
    std::size_t k = 0;
    while (k + 1 < count && keys[k + 1].mTime <= ticks) ++k;
    return k;
  }

  static aiVector3D position_at(const aiNodeAnim* a, double ticks) {
    const std::size_t k = segment(a->mPositionKeys, a->mNumPositionKeys, ticks);
    if (k + 1 >= a->mNumPositionKeys || ticks <= a->mPositionKeys[0].mTime) return a->mPositionKeys[k].mValue;
    const aiVectorKey& p = a->mPositionKeys[k];
    const aiVectorKey& q = a->mPositionKeys[k + 1];
    const auto t = static_cast<ai_real>((ticks - p.mTime) / (q.mTime - p.mTime));
    return p.mValue + (q.mValue - p.mValue) * t;
  }

  static aiQuaternion rotation_at(const aiNodeAnim* a, double ticks) {
    const std::size_t k = segment(a->mRotationKeys, a->mNumRotationKeys, ticks);
    if (k + 1 >= a->mNumRotationKeys || ticks <= a->mRotationKeys[0].mTime) return a->mRotationKeys[k].mValue;
    const aiQuatKey& p = a->mRotationKeys[k];
    const aiQuatKey& q = a->mRotationKeys[k + 1];
    aiQuaternion out;
    aiQuaternion::Interpolate(out, p.mValue, q.mValue, static_cast<ai_real>((ticks - p.mTime) / (q.mTime - p.mTime)));
    return out.Normalize();
  }

  void walk(const aiNode* node, const aiMatrix4x4& parent, double ticks, std::vector<Eigen::Vector3d>& out) const {
    aiMatrix4x4 local = node->mTransformation;
    if (const aiNodeAnim* a = channel(node->mName.C_Str())) {
      aiVector3D scaling, translation;
      aiQuaternion rotation;
      node->mTransformation.Decompose(scaling, rotation, translation);
      if (a->mNumPositionKeys > 0) translation = position_at(a, ticks);
      if (a->mNumRotationKeys > 0) rotation = rotation_at(a, ticks);
      local = aiMatrix4x4(scaling, rotation, translation);
    }
    const aiMatrix4x4 world = parent * local;
    const auto it = index_.find(node->mName.C_Str());
    if (it != index_.end()) out[static_cast<std::size_t>(it->second)] = Eigen::Vector3d(world.a4, world.b4, world.c4);
    for (unsigned c = 0; c < node->mNumChildren; ++c) walk(node->mChildren[c], world, ticks, out);
  }

  Assimp::Importer importer_;
  const aiScene* scene_ = nullptr;
  const aiAnimation* animation_ = nullptr;
  std::map<std::string, int> index_;
  std::map<std::string, const aiNodeAnim*> channels_;
};

TEST_P(GltfClients, AssimpPlaysKeyScopesReconstruction) {
  const Exported e = export_clip(GetParam());
  const AssimpPlayer player(e.file, e.names);
  ASSERT_TRUE(player.ok()) << player.error();
  ASSERT_NE(player.animation(), nullptr);
  ASSERT_GT(player.animation()->mTicksPerSecond, 0.0);
  const double frame_time = e.clip->motion.frame_time;
  std::vector<int> frames = every_frame(e);
  if (GetParam().interpolation == extract::Interpolation::Cubic) {
    // Assimp keeps a CUBICSPLINE sampler's values alone: the keys' times and poses are what it can
    // check. Every joint with three rotation channels has one key per key-frame, at its time.
    int curves = 0;
    for (std::size_t j = 0; j < e.clip->motion.joints.size(); ++j) {
      const base::JointChannels& joint = e.clip->motion.joints[j];
      if (joint.rotation_count != 3) continue;
      const int point = static_cast<int>(std::find(e.clip->point_joint.begin(), e.clip->point_joint.end(),
                                                   static_cast<int>(j)) - e.clip->point_joint.begin());
      const aiNodeAnim* channel = player.channel(e.names[static_cast<std::size_t>(point)]);
      ASSERT_NE(channel, nullptr) << e.names[static_cast<std::size_t>(point)];
      ASSERT_EQ(channel->mNumRotationKeys, e.keys.size()) << e.names[static_cast<std::size_t>(point)];
      for (std::size_t k = 0; k < e.keys.size(); ++k)
        EXPECT_NEAR(channel->mRotationKeys[k].mTime / player.animation()->mTicksPerSecond, e.keys[k] * frame_time,
                    1e-5);
      ++curves;
    }
    EXPECT_GT(curves, 0);
    frames = e.keys;
  }
  const double worst = largest_error(e, frames, [&](int f) { return player.positions(f * frame_time, e.names.size()); });
  RecordProperty("max_error_over_extent", std::to_string(worst / e.extent));
  EXPECT_LE(worst, 1e-4 * e.extent) << "largest error " << worst << " m, extent " << e.extent << " m, over "
                                    << frames.size() << " frames";
}

// three.js's world positions of every node at every frame of the clip, or a message.
struct ThreeRun {
  std::string failure;
  std::vector<double> positions;  // frames x nodes x 3
};

ThreeRun three_positions(const Exported& e) {
  ThreeRun result;
  const fs::path out = fs::path(e.file).replace_extension(".three.bin");
  char frame_time[64];
  std::snprintf(frame_time, sizeof frame_time, "%.17g", e.clip->motion.frame_time);
  const test::CliRun run = test::run_shell(node_program() + " '" KEYSCOPE_GLTF_JS_DIR "/sample_three.mjs' '" +
                                           e.file.string() + "' " + std::to_string(e.clip->frame_count()) + " " +
                                           frame_time + " '" + out.string() + "' 2>&1");
  if (run.code != 0) {
    result.failure = "sample_three.mjs exited " + std::to_string(run.code) + ": " + run.out;
    return result;
  }
  std::ifstream in(out, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  fs::remove(out);
  if (bytes.size() != static_cast<std::size_t>(e.clip->frame_count()) * e.names.size() * 3 * sizeof(double)) {
    result.failure = "sample_three.mjs wrote " + std::to_string(bytes.size()) + " bytes";
    return result;
  }
  result.positions.resize(bytes.size() / sizeof(double));
  std::memcpy(result.positions.data(), bytes.data(), bytes.size());
  return result;
}

double three_error(const Exported& e, const ThreeRun& three) {
  const std::size_t nodes = e.names.size();
  return largest_error(e, every_frame(e), [&](int f) {
    std::vector<Eigen::Vector3d> positions(nodes);
    for (std::size_t n = 0; n < nodes; ++n) {
      const double* p = three.positions.data() + (static_cast<std::size_t>(f) * nodes + n) * 3;
      positions[n] = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    return positions;
  });
}

TEST_P(GltfClients, ThreeJsPlaysKeyScopesReconstruction) {
  REQUIRE_NODE_PACKAGES();
  const Exported e = export_clip(GetParam());
  const ThreeRun three = three_positions(e);
  ASSERT_TRUE(three.failure.empty()) << three.failure;
  const double worst = three_error(e, three);
  RecordProperty("max_error_over_extent", std::to_string(worst / e.extent));
  EXPECT_LE(worst, 1e-4 * e.extent) << "largest error " << worst << " m, extent " << e.extent << " m";
}

std::vector<ExportCase> cmu_cases() {
  std::vector<ExportCase> cases;
  for (const char* name : {"01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"}) {
    const fs::path clip = fs::path(KEYSCOPE_CMU_DIR) / name;
    cases.push_back({clip, extract::Interpolation::Slerp, ".glb"});
    cases.push_back({clip, extract::Interpolation::Slerp, ".gltf"});
    cases.push_back({clip, extract::Interpolation::Cubic, ".glb"});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Cmu, GltfClients, testing::ValuesIn(cmu_cases()),
                         [](const testing::TestParamInfo<ExportCase>& param_info) { return case_name(param_info.param); });

// The shared corpus, one test over every clip (its list is empty in a fresh clone).
TEST(GltfClientsBandaiNamco, EveryClipValidatesAndPlaysInAssimpAndThreeJs) {
  const std::vector<fs::path> clips = test::bandai_namco_clips();
  SKIP_WITHOUT_BANDAI_NAMCO(clips);
  for (const fs::path& clip : clips)
    for (const extract::Interpolation interpolation : {extract::Interpolation::Slerp, extract::Interpolation::Cubic}) {
      SCOPED_TRACE(clip.filename().string() + " " + std::string(extract::to_string(interpolation)));
      const ExportCase c{clip, interpolation, ".glb"};
      const Exported e = export_clip(c);
      const AssimpPlayer player(e.file, e.names);
      ASSERT_TRUE(player.ok()) << player.error();
      const std::vector<int> frames = interpolation == extract::Interpolation::Cubic ? e.keys : every_frame(e);
      const double assimp = largest_error(
          e, frames, [&](int f) { return player.positions(f * e.clip->motion.frame_time, e.names.size()); });
      EXPECT_LE(assimp, 1e-4 * e.extent) << "Assimp: largest error " << assimp << " m, extent " << e.extent;
      if (node_program().empty()) continue;
      const test::CliRun valid = test::run_shell(node_program() + " '" KEYSCOPE_GLTF_JS_DIR "/validate.mjs' '" +
                                                 e.file.string() + "' 2>&1");
      EXPECT_EQ(valid.code, 0) << valid.out;
      const ThreeRun three = three_positions(e);
      ASSERT_TRUE(three.failure.empty()) << three.failure;
      const double worst = three_error(e, three);
      EXPECT_LE(worst, 1e-4 * e.extent) << "three.js: largest error " << worst << " m, extent " << e.extent;
    }
  if (node_program().empty()) GTEST_SKIP() << "node not found: the validator did not run on the corpus";
}

TEST(GltfExportCommand, LinearIsRefusedInOneLineWithExitTwo) {
  const fs::path out = fs::path(KEYSCOPE_BINARY_DIR) / "gltf_exports" / "refused.glb";
  fs::remove(out);
  const test::CliRunApart run = test::run_keyscope_apart("export " KEYSCOPE_CMU_DIR "/01_01.bvh --out '" +
                                                         out.string() + "' --interp linear");
  EXPECT_EQ(run.code, 2);
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_NE(run.err.find("--interp slerp"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--interp cubic"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(GltfExportCommand, ScaleOverridesTheUnitsGuess) {
  const fs::path folder = fs::path(KEYSCOPE_BINARY_DIR) / "gltf_exports";
  fs::create_directories(folder);
  const fs::path guessed = folder / "scale_guessed.gltf";
  const fs::path scaled = folder / "scale_one.gltf";
  const std::string clip = KEYSCOPE_CMU_DIR "/01_01.bvh";
  ASSERT_EQ(test::run_keyscope("export " + clip + " --method uniform --keys 20 --out '" + guessed.string() + "'", false).code, 0);
  ASSERT_EQ(test::run_keyscope("export " + clip + " --method uniform --keys 20 --scale 1 --out '" + scaled.string() + "'", false).code, 0);
  tinygltf::TinyGLTF reader;
  tinygltf::Model a, b;
  std::string error, warning;
  ASSERT_TRUE(reader.LoadASCIIFromFile(&a, &error, &warning, guessed.string())) << error;
  ASSERT_TRUE(reader.LoadASCIIFromFile(&b, &error, &warning, scaled.string())) << error;
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  const auto clip_data = analysis::read_clip(clip, analysis::MotionReading{});
  const double metres = guessed_metres_per_unit(*clip_data);
  for (std::size_t i = 0; i < a.nodes.size(); ++i)
    for (std::size_t c = 0; c < 3; ++c)
      EXPECT_NEAR(a.nodes[i].translation[c], b.nodes[i].translation[c] * metres, 1e-12) << a.nodes[i].name;
  EXPECT_EQ(a.animations.at(0).extras.Get("keyscope_key_frames").ArrayLen(), 20u);
  EXPECT_EQ(test::run_keyscope("export " + clip + " --scale 0 --out '" + scaled.string() + "'", false).code, 2);
}

}  // namespace
}  // namespace keyscope::gltf
