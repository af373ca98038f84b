#!/usr/bin/env bash
# The tables of docs/performance.md's "Linear, slerp and cubic" section: on each clip, the exact
# optimum (`--method optimal`) at one key count reconstructed by each interpolation, and the key
# count the error budget needs for 1 cm and for 2 degrees under each. Prints Markdown rows:
#   clip | keys | interp | Eq. 7 | position mean / max (file units) | position mean / max (cm) |
#        optimum's CPU time | keys for 1 cm | keys for 2 deg
#
#   scripts/measure-cubic.sh [build dir] CLIP.bvh[:KEYS] ...   (KEYS: default the paper's count)
#
# Needs jq. The CPU time is the process's user time (the machine may be shared).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
shift
keyscope="$build/app/keyscope"
[ -x "$keyscope" ] || { echo "error: $keyscope not found" >&2; exit 2; }
command -v jq >/dev/null || { echo "error: jq is needed" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| clip | keys | interp | Eq. 7 | pos mean / max (units) | pos mean / max (cm) | optimum CPU (s) | keys for 1 cm | keys for 2 deg |"
echo "|---|---|---|---|---|---|---|---|---|"
for spec in "$@"; do
  clip=${spec%%:*}
  keys=""
  [ "$clip" != "$spec" ] && keys=${spec##*:}
  if [ -z "$keys" ]; then  # the paper's count, floor(N / 25) + 2
    frames=$("$keyscope" extract "$clip" --method uniform --json - | jq '.frames')
    keys=$((frames / 25 + 2))
  fi
  name=$(basename "$clip" .bvh)
  for interp in linear slerp cubic; do
    /usr/bin/time -f "%U" -o "$work/time" "$keyscope" extract "$clip" --method optimal --keys "$keys" --interp "$interp" \
      --json "$work/optimal.json" > /dev/null
    cm=$("$keyscope" extract "$clip" --max-error 1cm --interp "$interp" --json - | jq '.key_count')
    deg=$("$keyscope" extract "$clip" --max-error 2deg --interp "$interp" --json - | jq '.key_count')
    jq -r --arg name "$name" --arg interp "$interp" --arg time "$(cat "$work/time")" --arg cm "$cm" --arg deg "$deg" \
      '"| \($name) | \(.key_count) | \($interp) | \(.error.eq7 * 1000 | round / 1000) | \(.error.position_mean * 1000 | round / 1000) / \(.error.position_max * 1000 | round / 1000) | \(.error.position_mean_cm * 1000 | round / 1000) / \(.error.position_max_cm * 1000 | round / 1000) | \($time) | \($cm) | \($deg) |"' \
      "$work/optimal.json"
  done
done
