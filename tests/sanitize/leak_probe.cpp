// Sanitizer build only (tests/sanitize/CMakeLists.txt): shows that lsan.supp hides Mesa's own
// leaks and nothing of ours. It renders a frame through a real OSMesa context (so Mesa leaks
// what it always leaks); with --leak it also loses a block allocated here, in KeyScope code.
// ctest expects: no report without --leak; with --leak LeakSanitizer reports exactly that block
// (its size and deliberate_leak in the stack); and without the suppressions, Mesa's leaks.
#include <cstdio>
#include <cstring>
#include <exception>

#include "keyscope/render/gl.hpp"
#include "keyscope/render/offscreen_context.hpp"

namespace {

constexpr std::size_t kDeliberateLeakBytes = 4242;  // a size nothing else allocates
char* volatile leaked_block = nullptr;               // volatile: the allocation cannot be optimised away

[[gnu::noinline]] void deliberate_leak() {
  leaked_block = new char[kDeliberateLeakBytes];
  leaked_block[0] = 1;
  leaked_block = nullptr;  // the only pointer to the block is gone
}

}  // namespace

int main(int argc, char** argv) {
  const bool leak = argc > 1 && std::strcmp(argv[1], "--leak") == 0;
  try {
    keyscope::render::OffscreenContext context(32, 32);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const keyscope::render::Image image = context.read_pixels();
    if (image.empty()) {
      std::fprintf(stderr, "leak_probe: empty picture\n");
      return 1;
    }
  } catch (const std::exception& error) {
    std::fprintf(stderr, "leak_probe: %s\n", error.what());
    return 1;
  }
  if (leak) deliberate_leak();
  std::printf("leak_probe: rendered a frame through OSMesa%s\n", leak ? ", leaked 4242 bytes" : "");
  return 0;
}
