#!/usr/bin/env bash
# `keyscope view` started on a long clip has llvmpipe rasterize on the drawing thread
# (LP_NUM_THREADS=0, app/viewer/core_sharing.hpp), unless the user set LP_NUM_THREADS; on a short
# clip it leaves the driver alone. The benchmark's first line says when it set it, and how many
# rasterizer threads the process has: none on a long clip, the user's number where it is theirs,
# llvmpipe's default on a short clip (one per core, up to its maximum; none on a single core).
#   tests/app/check_rasterizer_threads.sh MAKE_LONG_CLIP SHORT.bvh -- COMMAND...
# COMMAND... runs keyscope (under Xvfb); it is given `view CLIP --bench-frames 3`.
set -u
make_long_clip=$1 short=$2
shift 3
command=("$@")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$make_long_clip" "$dir/long.bvh" 6000 "$short" || { echo "check_rasterizer_threads.sh: no long clip" >&2; exit 1; }
marker="LP_NUM_THREADS=0 (long clip)"
cores=$(nproc)
failed=0
# view CLIP WANT THREADS [SETTING...]: the benchmark's output must (WANT 1) or must not (0) name
# the setting, and name THREADS rasterizer threads (an extended regex); SETTING (VAR=VALUE) goes
# into the environment, which has no LP_NUM_THREADS otherwise.
view() {
  local clip=$1 want=$2 threads=$3 status=0 found=0 output
  shift 3
  output=$(env -u LP_NUM_THREADS "$@" "${command[@]}" view "$clip" --bench-frames 3 2>&1) || status=$?
  printf "%s\n" "$output"
  if [ "$status" -ne 0 ]; then
    echo "check_rasterizer_threads.sh: exit $status on $clip $*" >&2
    failed=1
    return
  fi
  grep -qF "$marker" <<<"$output" && found=1
  if [ "$found" -ne "$want" ]; then
    echo "check_rasterizer_threads.sh: '$marker' $([ "$want" -eq 1 ] && echo missing || echo unexpected) on $clip $*" >&2
    failed=1
  fi
  if ! grep -qE "llvmpipe rasterizer threads: $threads[;)]" <<<"$output"; then
    echo "check_rasterizer_threads.sh: not $threads rasterizer threads on $clip $*" >&2
    failed=1
  fi
}
view "$dir/long.bvh" 1 0
view "$dir/long.bvh" 0 2 LP_NUM_THREADS=2
view "$short" 0 "$([ "$cores" -gt 1 ] && echo "[1-9][0-9]*" || echo 0)"
exit "$failed"
