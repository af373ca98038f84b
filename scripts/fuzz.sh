#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and runs each of them.
#
#   scripts/fuzz.sh HOURS        run every target for HOURS (fractions allowed: 0.5), all at once,
#                                one process per target; keeps what they learn in build-fuzz/corpus/
#   scripts/fuzz.sh --seconds N  run the targets one after another for N seconds each, from a
#                                fixed seed (KEYSCOPE_FUZZ_SEED, default 1; CI: 25 s)
#   scripts/fuzz.sh --replay     only run every file of tests/corpus/ through every target once
#
# Seeds: tests/corpus/valid and tests/corpus/invalid (and, for the extraction target, its own
# folder tests/fuzz/seeds/extract). Dictionary: tests/fuzz/bvh.dict. A crash is written to
# build-fuzz/crashes/<target>/; minimise it with
#   build-fuzz/tests/fuzz/<target> -minimize_crash=1 -runs=10000 -exact_artifact_path=min.bvh CRASH
# and keep it in tests/corpus/invalid/ (or valid/) with an entry in tests/corpus/manifest_extra.json.
set -euo pipefail
cd "$(dirname "$0")/.."

mode=hours
amount=${1:-1}
case "${1:-}" in
  --seconds) mode=seconds; amount=${2:?"--seconds needs a number"} ;;
  --replay) mode=replay ;;
  -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
esac

build_dir=${KEYSCOPE_FUZZ_BUILD_DIR:-build-fuzz}
if [ ! -f "$build_dir/build.ninja" ]; then
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DKEYSCOPE_FUZZ=ON \
    -DKEYSCOPE_BUILD_VIEWER=OFF -DKEYSCOPE_BUILD_BENCH=OFF >/dev/null
fi
cmake --build "$build_dir" --parallel "$(nproc)" --target keyscope_fuzzers

targets=()
for t in fuzz_bvh_read fuzz_bvh_roundtrip fuzz_extract; do
  [ -x "$build_dir/tests/fuzz/$t" ] && targets+=("$t")
done

seeds_for() {  # the seed folders of a target
  if [ "$1" = fuzz_extract ]; then echo tests/fuzz/seeds/extract tests/corpus/valid
  else echo tests/corpus/valid tests/corpus/invalid; fi
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# Replay: every corpus file through every target, once each (libFuzzer runs files given by name).
for t in "${targets[@]}"; do
  mapfile -t files < <(find $(seeds_for "$t") -type f | sort)
  echo "fuzz: replaying ${#files[@]} corpus files through $t"
  "$build_dir/tests/fuzz/$t" "${files[@]}" >"$build_dir/replay-$t.log" 2>&1 ||
    { tail -40 "$build_dir/replay-$t.log"; echo "fuzz: $t failed on the corpus"; exit 1; }
done
[ "$mode" = replay ] && exit 0

if [ "$mode" = seconds ]; then
  seconds=$amount
else
  seconds=$(awk -v h="$amount" 'BEGIN { printf "%d", h * 3600 }')
fi

run_target() {  # target seconds: fuzz it, print "target: N runs in S s", fail on a crash
  local t=$1 s=$2 work="$build_dir/corpus/$1" crashes="$build_dir/crashes/$1"
  mkdir -p "$work" "$crashes"
  local status=0
  "$build_dir/tests/fuzz/$t" "$work" $(seeds_for "$t") -dict=tests/fuzz/bvh.dict \
    -max_total_time="$s" -max_len=8192 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$crashes/" $seed_option >"$build_dir/fuzz-$t.log" 2>&1 || status=$?
  local runs
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build_dir/fuzz-$t.log" | tail -1)
  echo "fuzz: $t: ${runs:-?} executions in $s s, corpus $(find "$work" -type f | wc -l) files"
  if [ "$status" -ne 0 ]; then
    tail -60 "$build_dir/fuzz-$t.log"
    echo "fuzz: $t found a crash: $(ls "$crashes")"
    return 1
  fi
}

# Short runs (CI) start from a fixed seed so that main stays reproducible; long runs explore.
seed_option=
[ "$mode" = seconds ] && seed_option="-seed=${KEYSCOPE_FUZZ_SEED:-1}"

failed=0
if [ "$mode" = seconds ]; then
  for t in "${targets[@]}"; do run_target "$t" "$seconds" || failed=1; done
else
  pids=()
  for t in "${targets[@]}"; do run_target "$t" "$seconds" & pids+=($!); done
  for p in "${pids[@]}"; do wait "$p" || failed=1; done
fi
exit "$failed"
