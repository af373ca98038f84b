#!/usr/bin/env bash
# The README's run command: set everything up, then the main job on the default clip.
# With a display: the viewer. Without one: what can be done headless.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
clip=${1:-/usr/share/assimp/models/BVH/01_01.bvh}
[ -f "$clip" ] || clip=assets/clips/fallback.bvh
if [ -n "${DISPLAY:-}" ] && build/app/keyscope view --help >/dev/null 2>&1; then
  exec build/app/keyscope view "$clip"
fi
build/app/keyscope info "$clip"
# Headless: the viewer drawn offscreen (what the window would show) and the key-frame summary.
picture="build/keyscope-$(basename "$clip" .bvh).png"
build/app/keyscope render "$clip" --out "$picture"
if build/app/keyscope extract --help >/dev/null 2>&1; then build/app/keyscope extract "$clip"; fi
echo "run: the viewer's picture is $(realpath "$picture")"
