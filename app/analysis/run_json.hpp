#pragma once
// The JSON of one run: what `keyscope extract --json` writes and the viewer's "Export keys"
// writes, byte for byte (docs/cli.md lists every field).

#include <nlohmann/json.hpp>

#include <string>

#include "loaded_clip.hpp"
#include "run.hpp"

namespace keyscope::analysis {

// file, frames, frame_time, method, interpolation, keys, error{eq7, position_mean, ...},
// settings, glitches, continuous_angles and, for ISODATA, clusters, threshold{T, D_T, curve},
// parameters, iterations and the cluster summary.
nlohmann::json to_json(const LoadedClip& clip, const Run& run);

// The text every JSON output is: json.dump(1) and a newline.
std::string json_text(const nlohmann::json& json);

}  // namespace keyscope::analysis
