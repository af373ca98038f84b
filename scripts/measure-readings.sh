#!/usr/bin/env bash
# The table at the top of docs/paper-readings.md: `keyscope extract FILE --json -` on the three
# CMU clips with the defaults and with one option changed per row; each cell is
# "keys / E / T=T" (E = Eq. 7, error.eq7). Give two build folders to print both figures in each
# cell, "before -> after" (e.g. a build of the previous commit against this one).
#
#   scripts/measure-readings.sh [build dir] [second build dir]     (default: build)
#
# Environment: KEYSCOPE_CMU_DIR (default /usr/share/assimp/models/BVH). Needs jq. Rows whose
# option a build does not know print "?" for that build.
set -euo pipefail
cd "$(dirname "$0")/.."
builds=("${1:-build}")
[ $# -ge 2 ] && builds+=("$2")
for b in "${builds[@]}"; do
  [ -x "$b/app/keyscope" ] || { echo "error: $b/app/keyscope not found" >&2; exit 2; }
done
command -v jq >/dev/null || { echo "error: jq is needed" >&2; exit 2; }
cmu_dir=${KEYSCOPE_CMU_DIR:-/usr/share/assimp/models/BVH}
clips=(01_01 01_03 Boxing_Toes)
rows=("" "--dispersion variance" "--dispersion printed" "--tpose keep" "--initial adjacent" "--clusters pose"
      "--clusters pose --pose-window inf" "--thresholds dynamic" "--angles raw" "--weights equal"
      "--rate-scaling per-frame" "--no-band" "--interp slerp" "--distance rotation" "--glitches keep")

cell() {  # build clip options -> "keys / E / T=T"
  "$1/app/keyscope" extract "$cmu_dir/$2.bvh" --json - $3 2>/dev/null |
    jq -r '"\(.key_count) / \((.error.eq7 // -1) * 1000 | round / 1000) / T=\(.threshold.T)"' 2>/dev/null || echo "?"
}

echo "| setting | 01_01 keys / E / T | 01_03 | Boxing_Toes |"
echo "|---|---|---|---|"
for row in "${rows[@]}"; do
  line="| ${row:-defaults} |"
  for clip in "${clips[@]}"; do
    text=$(cell "${builds[0]}" "$clip" "$row")
    if [ ${#builds[@]} -eq 2 ]; then
      after=$(cell "${builds[1]}" "$clip" "$row")
      [ "$after" != "$text" ] && text="$text -> **$after**"
    fi
    line="$line $text |"
  done
  echo "$line"
done
