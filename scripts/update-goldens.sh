#!/usr/bin/env bash
# Refreshes the golden pictures of the screenshot tests (tests/golden/*.png) on purpose: after
# a deliberate change of what the renderer or a panel draws. Builds, runs every Screenshot*
# test in update mode, then runs them again normally. Look at the new pictures (git diff shows
# which changed; build/screenshots/ has the same pictures) before committing them.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${KEYSCOPE_BUILD_DIR:-build}
[ -f "$build_dir/CMakeCache.txt" ] || cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" --parallel "$(nproc)"
KEYSCOPE_UPDATE_GOLDENS=1 ctest --test-dir "$build_dir" -R Screenshot --output-on-failure
ctest --test-dir "$build_dir" -R Screenshot --output-on-failure
git status --short -- tests/golden
