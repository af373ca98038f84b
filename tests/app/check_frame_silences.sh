#!/bin/sh
# scripts/frame-silences.awk on a made-up trace with a known answer: two CPUs sampled every
# 0.25 ms (0.125 ms apart) for one second, but for a 10 ms stretch in which neither was, and a
# frame log around it. Frame 3 (20 ms) holds the whole silence: 10 ms ran, explained. Frame 5
# (18 ms) has none: slow on its own. Frame 4 (17 ms) starts 4 ms before the silence's end: 13 ms
# ran, explained. Frame 0 (slow, builds caches) and the frames within the threshold are left out.
# A log without start_s is refused.
#   tests/app/check_frame_silences.sh scripts/frame-silences.awk
set -u
awk_file=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Samples from t = 100 s to 101 s, none after 100.49975 s until 100.510 s: silent from one period
# (0.25 ms) after the last sample, [100.500, 100.510).
# As `perf script -F comm,tid,cpu,time` prints them: CPU 0 runs the UI ("exe"), CPU 1 llvmpipe's
# rasterizer, but for 18 ms of frame 5 in which it runs a kernel thread.
awk 'BEGIN {
  for (i = 0; i < 8000; ++i) {
    t = 100 + i * 0.000125
    if (t >= 100.4998 && t < 100.51) continue
    if (i % 2 == 0) task = "exe 9571 [000]"
    else if (t >= 100.7 && t < 100.718) task = "kcompactd0 38 [001]"
    else task = "llvmpipe-0 9574 [001]"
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
CSV
out=$(awk -f "$awk_file" -v threshold_ms=16 "$work/samples.txt" "$work/frames.csv") ||
  { echo "check_frame_silences.sh: the awk failed"; exit 1; }
printf '%s\n' "$out"
# Frame 3's samples: 20 on each CPU after the silence, 20 on CPU 0 and 19 on CPU 1 before it.
expected='frame 3 (weight-change, run on): 20.00 ms, the machine ran nothing for 10.00 ms of it (longest 10.00 ms): 10.00 ms ran; ran: exe 10.00, llvmpipe-0 9.75
frame 4 (playing): 17.00 ms, the machine ran nothing for 4.00 ms of it (longest 4.00 ms): 13.00 ms ran; ran: exe 13.00, llvmpipe-0 13.00
frame 5 (playing): 18.00 ms, the machine ran nothing for 0.00 ms of it (longest 0.00 ms): 18.00 ms ran; ran: exe 18.00, kcompactd0 18.00
slow frames 3 explained 2'
[ "$out" = "$expected" ] || { printf 'check_frame_silences.sh: expected\n%s\n' "$expected"; exit 1; }
# A log of an older build, without start_s: an error, exit 1.
cut -d, -f1-10 "$work/frames.csv" >"$work/old.csv"
if awk -f "$awk_file" "$work/samples.txt" "$work/old.csv" >"$work/old.out" 2>"$work/old.err"; then
  echo "check_frame_silences.sh: a log without start_s was taken"; exit 1
fi
grep -q "has no frame_ms and start_s columns" "$work/old.err" ||
  { echo "check_frame_silences.sh: no error for a log without start_s"; cat "$work/old.err"; exit 1; }
echo "frame silences: as expected"
