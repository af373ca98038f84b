# keyscope_analysis: the one analysis core the CLI commands and the viewer share. A clip loaded
# once (analysis::LoadedClip), one run of a request on it (analysis::run) and its JSON
# (analysis::to_json). No CLI11, no GL, no ImGui: it throws typed errors (errors.hpp), and only
# the commands turn them into exit codes.
add_library(keyscope_analysis STATIC
  clip_checks.cpp
  loaded_clip.cpp
  request.cpp
  run.cpp
  run_bvh.cpp
  run_json.cpp
)
target_include_directories(keyscope_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(keyscope_analysis PUBLIC keyscope_motion keyscope_extract nlohmann_json::nlohmann_json
  PRIVATE keyscope_warnings)
