#pragma once
// Files dropped on the viewer's window. GLFW reports a drop from inside glfwPollEvents with C
// strings that live for the callback only: the callback copies them here, and the window's loop
// opens them before its next UI frame (a test drops files the same way, without a window).

#include <string>
#include <vector>

#include "ui.hpp"
#include "viewer_state.hpp"

namespace keyscope::viewer {

class DroppedFiles {
 public:
  // Queues the paths of one drop (GLFW's drop callback arguments).
  void add(int count, const char* const* paths);
  bool empty() const { return pending_.empty(); }

  // Opens what was dropped since the last call. The viewer shows one clip, so of several files
  // dropped together it opens the first that loads, in the order they came, and says so in the
  // status line; when none loads, the current clip stays and the last one's error shows.
  // Returns whether a clip was opened.
  bool open_pending(ViewerState& state, UiState& ui);

 private:
  std::vector<std::string> pending_;
};

}  // namespace keyscope::viewer
