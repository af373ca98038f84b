#pragma once
// Each sub-command lives in a cmd_*.cpp of its own and registers itself on the root app.
// A command's callback throws keyscope::cli::Exit to end the program with a code.
#include <CLI/CLI.hpp>

namespace keyscope::cli {

struct Exit {
  int code;
};

// One line per command; main.cpp calls them in this order, which is also --help's order.
void register_info(CLI::App& app);  // cmd_info.cpp: keyscope info FILE.bvh [--json]
void register_extract(CLI::App& app);
void register_compare(CLI::App& app);
void register_table(CLI::App& app);
void register_batch(CLI::App& app);
void register_reduce(CLI::App& app);
void register_export(CLI::App& app);  // cmd_export.cpp: the keys as a glTF 2.0 animation
void register_view(CLI::App& app);    // cmd_view.cpp: the viewer window (and `keyscope FILE.bvh`)
void register_render(CLI::App& app);  // cmd_render.cpp: the viewer drawn offscreen to a PNG
}  // namespace keyscope::cli
