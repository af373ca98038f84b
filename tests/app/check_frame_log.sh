#!/bin/sh
# `keyscope view --bench-frame-log`: runs the benchmark with the log, then checks the CSV: its
# header, one row per frame in order (frame 0 of kind "first"), as many weight-change rows as
# asked, numbers that are times and counts, every frame at least as long as its parts, and start
# times (s, CLOCK_MONOTONIC) that go up, each frame starting after the one before has ended.
#   tests/app/check_frame_log.sh FRAMES CHANGES LOG -- COMMAND [ARGS...]
# COMMAND must write LOG (it is given --bench-frames FRAMES --bench-weight-changes CHANGES).
# With FRAMES "unwritable": LOG cannot be written; the command must exit 1 with an error that
# names LOG, and leave no file.
set -u
frames=$1 changes=$2 log=$3
shift 4
rm -f "$log"
if [ "$frames" = unwritable ]; then
  status=0
  output=$("$@" 2>&1 >/dev/null) || status=$?
  printf '%s\n' "$output"
  [ "$status" -eq 1 ] || { echo "check_frame_log.sh: exit $status, not 1" >&2; exit 1; }
  printf '%s\n' "$output" | grep -qF "error: cannot write $log" || { echo "check_frame_log.sh: no error naming $log" >&2; exit 1; }
  [ ! -e "$log" ] || { echo "check_frame_log.sh: $log was written" >&2; exit 1; }
  exit 0
fi
"$@" || { echo "check_frame_log.sh: the command exited $?" >&2; exit 1; }
[ -f "$log" ] || { echo "check_frame_log.sh: no log at $log" >&2; exit 1; }
awk -F, -v frames="$frames" -v changes="$changes" '
  NR == 1 {
    if ($0 != "frame,kind,frame_ms,swap_ms,panels_ms,viewport_ms,imgui_draw_ms,present_ms,panel_pixels_redrawn,run_pending,start_s") {
      print "bad header: " $0; bad = 1
    }
    next
  }
  {
    row = NR - 2
    if (NF != 11) { print "row " row ": " NF " fields"; bad = 1 }
    if ($1 != row) { print "row " row ": frame " $1; bad = 1 }
    if (row == 0 && $2 != "first") { print "frame 0 is " $2; bad = 1 }
    if (row > 0 && $2 != "playing" && $2 != "weight-change") { print "row " row ": kind " $2; bad = 1 }
    if ($2 == "weight-change") ++weight
    for (i = 3; i <= 9; ++i) if ($i !~ /^[0-9.e+-]+$/ || $i < 0) { print "row " row ": field " i " is " $i; bad = 1 }
    if ($10 != 0 && $10 != 1) { print "row " row ": run_pending " $10; bad = 1 }
    parts = $4 + $5 + $6 + $7 + $8
    if ($3 + 1e-3 < parts) { print "row " row ": frame " $3 " ms shorter than its parts " parts; bad = 1 }
    if ($11 !~ /^[0-9]+\.[0-9][0-9][0-9][0-9][0-9][0-9]$/) { print "row " row ": start_s " $11; bad = 1 }
    # The start is logged to the microsecond, the length unrounded: allow 2 us.
    if (row > 0 && $11 + 2e-6 < last_start + last_ms / 1000) {
      print "row " row ": starts at " $11 " s, before frame " row - 1 " ended (" last_start " s + " last_ms " ms)"; bad = 1
    }
    last_start = $11; last_ms = $3
  }
  END {
    if (NR - 1 != frames) { print NR - 1 " rows for " frames " frames"; bad = 1 }
    if (weight != changes) { print weight " weight-change rows for " changes " changes"; bad = 1 }
    if (bad) exit 1
    print "frame log: " frames " frames, " weight " weight changes"
  }' "$log"
