#!/bin/sh
# Runs a command on an Xvfb display of its own. Xvfb picks a free display number itself
# (-displayfd), so tests running in parallel never race for one (xvfb-run -a can). -noreset:
# without it Xvfb resets itself whenever its last client disconnects, and a test binary whose
# tests open and close a window one after another (or the next connection of the same binary)
# can find the server mid-reset: "X11: Failed to open display" (seen once under load).
#   tests/render/with_xvfb.sh COMMAND [ARGS...]
set -eu
dir=$(mktemp -d)
cleanup() {
  [ -n "${server:-}" ] && kill "$server" 2>/dev/null && wait "$server" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT INT TERM
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp -noreset 3>"$dir/display" 2>"$dir/log" &
server=$!
tries=0
while [ ! -s "$dir/display" ]; do
  tries=$((tries + 1))
  if [ "$tries" -gt 300 ] || ! kill -0 "$server" 2>/dev/null; then
    echo "with_xvfb.sh: Xvfb did not start:" >&2
    cat "$dir/log" >&2
    exit 1
  fi
  sleep 0.1
done
status=0
DISPLAY=":$(head -n 1 "$dir/display")" "$@" || status=$?
exit "$status"
