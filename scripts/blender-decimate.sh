#!/usr/bin/env bash
# Blender's Graph Editor Decimate on BVH clips at given key counts (scripts/blender-decimate.py
# says how it is measured). Not part of the test command: it installs Debian's blender when it is
# missing (as root) and runs it under Xvfb, one clip at a time.
#
#   scripts/blender-decimate.sh OUT_DIR CLIP.bvh:KEYS [CLIP.bvh:KEYS ...]
#
# Writes OUT_DIR/NAME-KEYS.json per clip (position mean and max in file units, the decimation's
# time in seconds, the keys each F-curve kept) and prints one line per clip.
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: scripts/blender-decimate.sh OUT_DIR CLIP.bvh:KEYS [...]" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
out=$1
shift
mkdir -p "$out"
if ! command -v blender >/dev/null; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends blender xvfb xauth
fi
for spec in "$@"; do
  clip=${spec%:*}
  keys=${spec##*:}
  name=$(basename "$clip" .bvh)
  json="$out/$name-$keys.json"
  xvfb-run -a -s "-screen 0 1280x1024x24" blender --factory-startup --python "$here/blender-decimate.py" -- \
    "$clip" "$keys" "$json" > "$out/$name-$keys.log" 2>&1 || { echo "error: blender failed, see $out/$name-$keys.log" >&2; exit 1; }
  python3 -c 'import json,sys; r=json.load(open(sys.argv[1])); print("%s keys %d: mean %.4g max %.4g (file units), decimate %.2f s, keys per curve %d..%d" % (sys.argv[2], r["keys_asked"], r["position_mean"], r["position_max"], r["decimate_seconds"], r["keys_per_curve_after"]["min"], r["keys_per_curve_after"]["max"]))' "$json" "$name"
done
