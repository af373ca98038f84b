#!/usr/bin/env bash
# Whether the viewer's slow frames are the viewer's or the machine's: runs a `keyscope view
# --bench-frames` command RUNS times under a system-wide perf trace (every CPU sampled every
# 0.25 ms, the idle loop included, stamped on CLOCK_MONOTONIC like the frame log's start_s), then
# for every frame over THRESHOLD ms says how much of it the host took: time in which no CPU of the
# machine ran, or in which the CPU running the UI, llvmpipe or the X server did not
# (frame-silences.awk), and which tasks ran the rest. On a VM that time is the host's.
#   scripts/attribute-frame-spikes.sh RUNS THRESHOLD_MS -- COMMAND [ARGS...]
# COMMAND is a benchmark run; the script adds --bench-frame-log. For example, on the 100k-frame
# clip (scripts/make-long-clip.sh) under Xvfb:
#   scripts/attribute-frame-spikes.sh 20 16 -- tests/render/with_xvfb.sh build/app/keyscope view \
#     long100k.bvh --bench-frames 800 --bench-weight-changes 4
# Needs perf (Debian's linux-perf) and the right to trace the whole system (root, or
# kernel.perf_event_paranoid <= 0). The trace itself costs a little: frames are a few percent slower.
set -euo pipefail
usage="usage: attribute-frame-spikes.sh RUNS THRESHOLD_MS -- COMMAND [ARGS...]"
runs=${1:?$usage}
threshold=${2:?$usage}
[ "${3:-}" = "--" ] || { echo "$usage" >&2; exit 2; }
shift 3
[ $# -gt 0 ] || { echo "$usage" >&2; exit 2; }
command -v perf >/dev/null || { echo "attribute-frame-spikes.sh: needs perf (apt-get install linux-perf)" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

slow=0 explained=0
for run in $(seq 1 "$runs"); do
  perf record -q -a -k CLOCK_MONOTONIC -e cpu-clock -c 250000 -o "$work/trace.data" -- \
    "$@" --bench-frame-log "$work/frames.csv" >"$work/report.txt" 2>"$work/perf.err" ||
    { cat "$work/report.txt" "$work/perf.err" >&2; echo "attribute-frame-spikes.sh: run $run failed" >&2; exit 1; }
  perf script -i "$work/trace.data" -F comm,tid,cpu,time 2>/dev/null >"$work/samples.txt"
  [ -s "$work/samples.txt" ] || { echo "attribute-frame-spikes.sh: perf recorded no samples" >&2; exit 1; }
  echo "run $run: $(grep -F 'slowest frame, weight changes included' "$work/report.txt" || echo 'no report')"
  awk -f "$here/frame-silences.awk" -v threshold_ms="$threshold" "$work/samples.txt" "$work/frames.csv" >"$work/out.txt"
  grep -v '^slow frames' "$work/out.txt" | sed 's/^/  /' || true
  read -r s e < <(awk '/^slow frames/ { print $3, $5 }' "$work/out.txt")
  slow=$((slow + s)) explained=$((explained + e))
done
echo "$runs runs: $slow frames over $threshold ms; $explained of them within $threshold ms but for the time the host took"
