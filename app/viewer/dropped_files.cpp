#include "dropped_files.hpp"

#include <utility>

namespace keyscope::viewer {

void DroppedFiles::add(int count, const char* const* paths) {
  for (int i = 0; i < count; ++i)
    if (paths[i] != nullptr) pending_.emplace_back(paths[i]);
}

bool DroppedFiles::open_pending(ViewerState& state, UiState& ui) {
  const std::vector<std::string> dropped = std::exchange(pending_, {});
  for (const std::string& path : dropped) {
    if (!open_clip(state, ui, path)) continue;
    if (dropped.size() > 1) {
      ui.requests.message = std::to_string(dropped.size()) + " files dropped: opened " + state.clip()->name +
                   " (the viewer shows one clip at a time)";
      ui.requests.message_is_error = false;
    }
    return true;
  }
  return false;
}

}  // namespace keyscope::viewer
