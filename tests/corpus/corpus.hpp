#pragma once
// Shared helpers of the corpus tests: where the corpus lives, its manifest, reading a file's
// bytes, and the manifest's per-file limit overrides.

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include "keyscope/motion/bvh_limits.hpp"

namespace keyscope::corpus {

inline std::filesystem::path corpus_dir() {
  return std::filesystem::path(KEYSCOPE_SOURCE_DIR) / "tests" / "corpus";
}

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// tests/corpus/manifest.json (written by make_corpus.py) merged with manifest_extra.json (the
// fuzzers' finds, kept by hand).
inline const nlohmann::json& manifest() {
  static const nlohmann::json merged = [] {
    nlohmann::json all = nlohmann::json::parse(read_bytes(corpus_dir() / "manifest.json"));
    const auto extra_path = corpus_dir() / "manifest_extra.json";
    if (std::filesystem::exists(extra_path)) {
      const auto extra = nlohmann::json::parse(read_bytes(extra_path));
      for (const char* folder : {"valid", "invalid"}) {
        if (extra.contains(folder)) all[folder].update(extra[folder]);
      }
    }
    return all;
  }();
  return merged;
}

// The names listed for `folder` ("valid" or "invalid"), sorted.
inline std::vector<std::string> manifest_names(const char* folder) {
  std::vector<std::string> names;
  for (const auto& [name, _] : manifest()[folder].items()) names.push_back(name);
  return names;
}

// The reader's default limits, with the entry's "limits" object (if any) applied on top.
inline motion::BvhLimits limits_for(const nlohmann::json& entry) {
  motion::BvhLimits limits;
  if (!entry.contains("limits")) return limits;
  for (const auto& [key, value] : entry["limits"].items()) {
    if (key == "max_input_bytes") limits.max_input_bytes = value.get<std::size_t>();
    else if (key == "max_depth") limits.max_depth = value.get<int>();
    else if (key == "max_joints") limits.max_joints = value.get<int>();
    else if (key == "max_name_length") limits.max_name_length = value.get<std::size_t>();
    else if (key == "max_frames") limits.max_frames = value.get<std::int64_t>();
    else if (key == "max_motion_values") limits.max_motion_values = value.get<std::int64_t>();
    else throw std::runtime_error("manifest: unknown limit " + key);
  }
  return limits;
}

}  // namespace keyscope::corpus
