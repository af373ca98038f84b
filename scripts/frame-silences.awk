# Lines up the slow frames of a `keyscope view --bench-frame-log` CSV with the times the machine
# ran nothing at all: the gaps in a system-wide `perf record -a -e cpu-clock` trace between two
# samples of any CPU. A CPU that runs anything, the idle loop included, is sampled every period
# (0.25 ms in attribute-frame-spikes.sh); during a benchmark frame at least one CPU is busy (the
# UI, its rasterizer or the X server), so a gap of more than `min_gap_ms` with no sample from any
# CPU is time that no CPU of the machine ran: on a VM, the host had taken all of them away.
#
#   awk -f frame-silences.awk -v threshold_ms=16 [-v min_gap_ms=1] [-v period_ms=0.25] SAMPLES FRAMES.csv
# A silence is counted from one sampling period (period_ms, each CPU's) after the last sample to
# the next: a CPU could have run for up to a period unsampled, so the count errs short.
# SAMPLES: one sample per line, `perf script -F comm,tid,cpu,time` (COMM TID [CPU] TIME:), its
# time in seconds on the frame log's clock (CLOCK_MONOTONIC: `perf record -k CLOCK_MONOTONIC`),
# in time order; a line of the time alone is taken too.
# Prints one line per frame longer than threshold_ms (frame 0, which builds caches, is left out)
# with what the CPUs ran in it (the busiest tasks, sampled ms summed over the CPUs; "swapper" is
# the idle loop),
# then a summary line: "slow frames N explained M" (M: the slow frames that ran for no more than
# threshold_ms once the silences are taken out).
BEGIN {
  FS = ","
  if (threshold_ms == "") threshold_ms = 16
  if (min_gap_ms == "") min_gap_ms = 1
  if (period_ms == "") period_ms = 0.25
  gaps = 0
}
# The samples: keep the gaps longer than min_gap_ms, as silences [start, end) in seconds.
FILENAME == ARGV[1] {
  n = split($0, field, " ")
  t = field[n]
  sub(/:$/, "", t)
  t += 0
  # The task: the line but for its last three fields (TID [CPU] TIME:); comms may hold spaces.
  task = ""
  for (i = 1; i <= n - 3; ++i) task = task (i > 1 ? " " : "") field[i]
  sample_time[samples] = t
  sample_task[samples] = task
  ++samples
  if (have_last && (t - last) * 1000 > min_gap_ms) {
    gap_start[gaps] = last + period_ms / 1000
    gap_end[gaps] = t
    ++gaps
  }
  if (!have_last || t > last) last = t
  have_last = 1
  next
}
# The frame log (header: frame,kind,frame_ms,...,run_pending,start_s).
FNR == 1 {
  for (i = 1; i <= NF; ++i) column[$i] = i
  if (!("frame_ms" in column) || !("start_s" in column)) {
    print "frame-silences.awk: " FILENAME " has no frame_ms and start_s columns" > "/dev/stderr"
    failed = 1
    exit 1
  }
  next
}
{
  ms = $column["frame_ms"] + 0
  if ($1 == 0 || ms <= threshold_ms) next
  from = $column["start_s"] + 0
  to = from + ms / 1000
  silent = 0
  longest = 0
  for (g = 0; g < gaps; ++g) {
    a = gap_start[g] > from ? gap_start[g] : from
    b = gap_end[g] < to ? gap_end[g] : to
    if (b > a) {
      silent += (b - a) * 1000
      if ((b - a) * 1000 > longest) longest = (b - a) * 1000
    }
  }
  ++slow
  if (ms - silent <= threshold_ms) ++explained
  pending = ("run_pending" in column) ? ($column["run_pending"] == 1 ? ", run on" : "") : ""
  printf "frame %d (%s%s): %.2f ms, the machine ran nothing for %.2f ms of it (longest %.2f ms): %.2f ms ran%s\n",
         $1, $2, pending, ms, silent, longest, ms - silent, busiest_tasks(from, to)
}
# "; ran: TASK MS, ..." for the samples in [from, to), the busiest first, at most four tasks; ""
# when the samples name no task.
function busiest_tasks(from, to,    lo, hi, mid, i, k, names, count, list, best, top, out) {
  lo = 0; hi = samples  # the first sample at or after `from`
  while (lo < hi) { mid = int((lo + hi) / 2); if (sample_time[mid] < from) lo = mid + 1; else hi = mid }
  k = 0
  for (i = lo; i < samples && sample_time[i] < to; ++i) {
    if (sample_task[i] == "") continue
    if (!(sample_task[i] in count)) names[k++] = sample_task[i]
    count[sample_task[i]] += period_ms
  }
  out = ""
  for (top = 0; top < 4 && top < k; ++top) {
    best = -1
    for (i = 0; i < k; ++i) if (!(names[i] in list) && (best < 0 || count[names[i]] > count[names[best]])) best = i
    list[names[best]] = 1
    out = out (top ? ", " : "; ran: ") sprintf("%s %.2f", names[best], count[names[best]])
  }
  return out
}
END {
  if (failed) exit 1
  printf "slow frames %d explained %d\n", slow, explained
}
