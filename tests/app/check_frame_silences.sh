#!/bin/sh
# scripts/frame-silences.awk on a made-up trace with a known answer: two CPUs sampled every
# 0.25 ms (0.125 ms apart) for one second, CPU 0 running the UI ("keyscope"), CPU 1 llvmpipe's
# rasterizer, and a frame log around these:
# - frame 3 (20 ms) holds a 10 ms stretch with no sample at all: under 10 ms ran, explained;
# - frame 4 (17 ms) starts 4 ms before that stretch ends: under 13 ms ran, explained;
# - frame 5 (18 ms): CPU 1 runs a kernel thread, nothing is away: slow on its own;
# - frame 6 (19 ms): CPU 0 goes 10 ms without a sample while running the UI: 9 ms ran, explained;
# - frame 7 (18 ms): CPU 1 goes 10 ms without a sample while running the runs' thread, which the
#   frame does not wait for: 18 ms ran.
# Frame 0 (slow, builds caches) and the frames within the threshold are left out. A log without
# start_s is refused.
#   tests/app/check_frame_silences.sh scripts/frame-silences.awk
set -u
awk_file=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Samples from t = 100 s to 101 s, as `perf script -F comm,tid,cpu,time` prints them. None after
# 100.49975 s until 100.510 s (silent from one period after the last sample: [100.500, 100.510));
# none on CPU 0 after 100.80175 s until 100.812 s ([100.802, 100.812)); none on CPU 1 in
# [100.9048, 100.915).
awk 'BEGIN {
  for (i = 0; i < 8000; ++i) {
    t = 100 + i * 0.000125
    if (t >= 100.4998 && t < 100.51) continue
    if (i % 2 == 0) {
      if (t >= 100.8018 && t < 100.812) continue
      task = "keyscope 9571 [000]"
    } else {
      if (t >= 100.9048 && t < 100.915) continue
      if (t >= 100.7 && t < 100.718) task = "kcompactd0 38 [001]"
      else if (t >= 100.9 && t < 100.925) task = "keyscope-run 9573 [001]"
      else task = "llvmpipe-0 9574 [001]"
    }
    printf "%s %.6f:\n", task, t
  }
}' >"$work/samples.txt"
cat >"$work/frames.csv" <<'CSV'
frame,kind,frame_ms,swap_ms,panels_ms,viewport_ms,imgui_draw_ms,present_ms,panel_pixels_redrawn,run_pending,start_s
0,first,90,0,1,30,40,19,597258,1,100.100000
1,playing,4,0,0.1,3,0.5,0.2,70,1,100.300000
2,playing,15.9,0,0.1,3,0.5,0.2,70,1,100.495000
3,weight-change,20,0,0.1,3,0.5,0.2,70,1,100.495000
4,playing,17,0,0.1,3,0.5,0.2,70,0,100.506000
5,playing,18,0,0.1,3,0.5,0.2,70,0,100.700000
6,playing,19,0,0.1,3,0.5,0.2,70,0,100.795000
7,playing,18,0,0.1,3,0.5,0.2,70,1,100.900000
CSV
out=$(awk -f "$awk_file" -v threshold_ms=16 "$work/samples.txt" "$work/frames.csv") ||
  { echo "check_frame_silences.sh: the awk failed"; exit 1; }
printf '%s\n' "$out"
# CPU 1's samples fall 0.125 ms after CPU 0's: its gap around frame 3's silence starts 0.125 ms
# earlier and ends 0.125 ms later, which the time the host took counts too (10.25 and 4.13 ms).
expected='frame 3 (weight-change, run on): 20.00 ms, the host took 10.25 ms of it (no CPU ran: 10.00 ms; CPU 0 away 10.00 ms while running keyscope; CPU 1 away 10.25 ms while running llvmpipe-0): 9.75 ms ran; ran: keyscope 10.00, llvmpipe-0 9.75
frame 4 (playing): 17.00 ms, the host took 4.13 ms of it (no CPU ran: 4.00 ms; CPU 0 away 4.00 ms while running keyscope; CPU 1 away 4.13 ms while running llvmpipe-0): 12.87 ms ran; ran: keyscope 13.00, llvmpipe-0 13.00
frame 5 (playing): 18.00 ms, the host took 0.00 ms of it (no CPU ran: 0.00 ms): 18.00 ms ran; ran: keyscope 18.00, kcompactd0 18.00
frame 6 (playing): 19.00 ms, the host took 10.00 ms of it (no CPU ran: 0.00 ms; CPU 0 away 10.00 ms while running keyscope): 9.00 ms ran; ran: llvmpipe-0 19.00, keyscope 9.25
frame 7 (playing, run on): 18.00 ms, the host took 0.00 ms of it (no CPU ran: 0.00 ms): 18.00 ms ran; ran: keyscope 18.00, keyscope-run 7.75
slow frames 5 explained 3'
[ "$out" = "$expected" ] || { printf 'check_frame_silences.sh: expected\n%s\n' "$expected"; exit 1; }
# A log of an older build, without start_s: an error, exit 1.
cut -d, -f1-10 "$work/frames.csv" >"$work/old.csv"
if awk -f "$awk_file" "$work/samples.txt" "$work/old.csv" >"$work/old.out" 2>"$work/old.err"; then
  echo "check_frame_silences.sh: a log without start_s was taken"; exit 1
fi
grep -q "has no frame_ms and start_s columns" "$work/old.err" ||
  { echo "check_frame_silences.sh: no error for a log without start_s"; cat "$work/old.err"; exit 1; }
echo "frame silences: as expected"
