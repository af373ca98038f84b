#!/usr/bin/env bash
# Whether two builds give the same results, bit for bit, on the Debian CMU clips: `extract --json`
# under sixteen settings (three of them cubic), `compare --json`, `batch` (every clip's JSON and summary.csv), `reduce`
# (the BVH bytes, keys only and resampled), `table`, `info` and two error messages. The wall times
# (time_ms and the table's time column) are left out. For a change that must not move a number
# (a refactoring): build the previous commit in a second folder, then
#
#   scripts/compare-builds.sh build ../previous/build
#
# Prints one line per difference and "same" or "N differences"; exit 0 when the same, 1 if not.
# Environment: KEYSCOPE_CMU_DIR (default /usr/share/assimp/models/BVH). Needs jq.
set -uo pipefail
cd "$(dirname "$0")/.."
[ $# -eq 2 ] || { echo "usage: scripts/compare-builds.sh NEW_BUILD OLD_BUILD" >&2; exit 2; }
new=$1/app/keyscope
old=$2/app/keyscope
for k in "$new" "$old"; do [ -x "$k" ] || { echo "error: $k not found" >&2; exit 2; }; done
command -v jq >/dev/null || { echo "error: jq is needed" >&2; exit 2; }
cmu=${KEYSCOPE_CMU_DIR:-/usr/share/assimp/models/BVH}
clips=(01_01 01_03 Boxing_Toes)
files=("${clips[@]/#/$cmu/}")
files=("${files[@]/%/.bvh}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
differences=0
differ() { echo "differs: $*"; differences=$((differences + 1)); }
untimed() { jq -S 'walk(if type == "object" then del(.time_ms) else . end)'; }

settings=("" "--method uniform" "--method optimal" "--method kmeans --keys 40" "--interp slerp"
  "--max-error 2cm" "--max-error 3deg" "--weights equal" "--distance rotation" "--clusters pose"
  "--tpose keep --glitches keep" "--euler-filter off" "--method optimal --interp slerp --keys 30"
  "--method optimal --interp cubic" "--method optimal --interp cubic --keys 40 --pin 100,900"
  "--interp cubic --max-error 1cm")
for clip in "${clips[@]}"; do
  file=$cmu/$clip.bvh
  for args in "${settings[@]}"; do
    # shellcheck disable=SC2086
    cmp -s <("$new" extract "$file" $args --json - 2>/dev/null | untimed) \
      <("$old" extract "$file" $args --json - 2>/dev/null | untimed) || differ "extract $clip $args"
  done
  cmp -s <("$new" compare "$file" --json - 2>/dev/null | untimed) \
    <("$old" compare "$file" --json - 2>/dev/null | untimed) || differ "compare $clip"
  cmp -s <("$new" info "$file" 2>&1) <("$old" info "$file" 2>&1) || differ "info $clip"
done

for side in new old; do
  k=$new; [ "$side" = old ] && k=$old
  mkdir -p "$work/$side"
  "$k" batch "${files[@]}" --out "$work/$side/batch" >/dev/null 2>&1
  "$k" reduce "$cmu/01_01.bvh" --out "$work/$side/keys.bvh" >/dev/null 2>&1
  "$k" reduce "$cmu/01_03.bvh" --resample --interp slerp --out "$work/$side/resampled.bvh" >/dev/null 2>&1
  "$k" table "${files[@]}" --json - 2>/dev/null | jq -S 'map(del(.time_ms))' > "$work/$side/table.json"
  "$k" extract /nonexistent.bvh > "$work/$side/error1.txt" 2>&1; echo "exit $?" >> "$work/$side/error1.txt"
  "$k" extract "$cmu/01_01.bvh" --weights "$work/no-such-weights" > "$work/$side/error2.txt" 2>&1
  echo "exit $?" >> "$work/$side/error2.txt"
done
for clip in "${clips[@]}"; do
  for side in new old; do [ -s "$work/$side/batch/$clip.json" ] || differ "batch wrote no $clip.json ($side)"; done
  cmp -s <(untimed < "$work/new/batch/$clip.json") <(untimed < "$work/old/batch/$clip.json") || differ "batch $clip.json"
done
# summary.csv: every column but the time.
time_column=$(head -1 "$work/new/batch/summary.csv" | tr ',' '\n' | grep -n '^time_ms$' | cut -d: -f1)
cmp -s <(cut -d, -f"${time_column:-999}" --complement "$work/new/batch/summary.csv") \
  <(cut -d, -f"${time_column:-999}" --complement "$work/old/batch/summary.csv") || differ "batch summary.csv"
for f in keys.bvh resampled.bvh table.json error1.txt error2.txt; do
  for side in new old; do [ -s "$work/$side/$f" ] || differ "no $f ($side)"; done
  cmp -s "$work/new/$f" "$work/old/$f" || differ "$f"
done
if [ "$differences" -eq 0 ]; then echo "same"; exit 0; fi
echo "$differences differences"
exit 1
