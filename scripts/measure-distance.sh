#!/usr/bin/env bash
# Measures Eq. 1's two readings (`--distance euler` and `--distance rotation`, the rest at the
# defaults) on the three CMU clips and, when the folder is there, on the Bandai Namco clips
# (CC BY-NC: read in place, never copied into the repository). Prints a markdown table, one row
# per clip: key count, Eq. 2's T, Eq. 7 (error.eq7) and the mean and max joint position error
# (cm), euler / rotation. The table of docs/paper-readings.md §1 "Eq. 1: Euler or rotation
# reading" comes from this script.
#
#   scripts/measure-distance.sh [build dir]     (default: build)
#
# Environment: KEYSCOPE_CMU_DIR (default /usr/share/assimp/models/BVH), KEYSCOPE_BANDAI_NAMCO_DIR
# (default /work/shared/corpus/bandai-namco; skipped when absent). Needs jq.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${1:-build}
keyscope="$build_dir/app/keyscope"
[ -x "$keyscope" ] || { echo "error: $keyscope not found (build it: cmake --build $build_dir --target keyscope)" >&2; exit 2; }
command -v jq >/dev/null || { echo "error: jq is needed" >&2; exit 2; }
cmu_dir=${KEYSCOPE_CMU_DIR:-/usr/share/assimp/models/BVH}
bandai_dir=${KEYSCOPE_BANDAI_NAMCO_DIR:-/work/shared/corpus/bandai-namco}

files=("$cmu_dir/01_01.bvh" "$cmu_dir/01_03.bvh" "$cmu_dir/Boxing_Toes.bvh")
if [ -d "$bandai_dir" ]; then
  while IFS= read -r file; do files+=("$file"); done < <(find "$bandai_dir" -maxdepth 1 -name '*.bvh' | sort)
else
  echo "note: $bandai_dir absent, CMU clips only" >&2
fi

# One run: "keys T eq7 mean_cm max_cm" (eq7 "-inf" when exact).
measure() {
  "$keyscope" extract "$1" --json - --distance "$2" 2>/dev/null |
    jq -r '[.key_count, .threshold.T, (.error.eq7 // "-inf"), .error.position_mean_cm, .error.position_max_cm]
           | map(if type == "number" then (. * 1000 | round / 1000) else . end) | @tsv'
}

echo "| clip | frames | keys euler / rotation | T euler / rotation | E (Eq. 7) euler / rotation | pos. mean cm euler / rotation | pos. max cm euler / rotation |"
echo "|---|---|---|---|---|---|---|"
for file in "${files[@]}"; do
  frames=$("$keyscope" extract "$file" --json - 2>/dev/null | jq -r '.frames')
  read -r ek et ee em ex < <(measure "$file" euler)
  read -r rk rt re rm rx < <(measure "$file" rotation)
  name=$(basename "$file" .bvh)
  echo "| $name | $frames | $ek / $rk | $et / $rt | $ee / $re | $em / $rm | $ex / $rx |"
done
