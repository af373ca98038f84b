#!/usr/bin/env bash
# A long clip for the viewer's and extract's benchmarks: a CMU clip's frame rows repeated until
# the clip has FRAMES frames (default 100000: 14 minutes at 120 Hz, a whole capture session).
# Not committed: made where the benchmark runs.
#   scripts/make-long-clip.sh OUT.bvh [FRAMES] [SOURCE.bvh]
set -euo pipefail
out=${1:?usage: make-long-clip.sh OUT.bvh [FRAMES] [SOURCE.bvh]}
frames=${2:-100000}
source=${3:-/usr/share/assimp/models/BVH/01_03.bvh}
awk -v want="$frames" '
  !in_motion { if ($1 == "Frames:") { in_motion = 1; next } print; next }
  /^Frame Time:/ { frame_time = $0; next }
  NF > 0 { rows[n++] = $0 }
  END {
    print "Frames: " want
    print frame_time
    for (i = 0; i < want; ++i) print rows[i % n]
  }' "$source" >"$out"
