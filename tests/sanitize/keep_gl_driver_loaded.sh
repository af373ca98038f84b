#!/bin/sh
# Sanitizer build only: runs a command with Mesa's DRI driver preloaded, so that it stays mapped
# until the process ends.
#   tests/sanitize/keep_gl_driver_loaded.sh DRIVER.so COMMAND [ARGS...]
# Why: a GLFW window loads the driver (swrast_dri.so, with libLLVM) through libGL and unloads it
# in glfwTerminate. What the driver still holds in its own globals then looks leaked to
# LeakSanitizer, which runs after that and can neither scan nor name the unmapped library
# ("<unknown module>", so no suppression could match it either). Preloaded, the driver is never
# unmapped: its globals are scanned like any library's and nothing needs suppressing.
# verify_asan_link_order=0: ASan checks that its runtime is the first library; a preload comes
# before it, harmlessly (the driver does not define malloc and friends).
set -eu
driver=$1
shift
LD_PRELOAD="$driver${LD_PRELOAD:+:$LD_PRELOAD}" \
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}verify_asan_link_order=0" \
  exec "$@"
