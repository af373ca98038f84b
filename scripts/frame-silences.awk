# Lines up the slow frames of a `keyscope view --bench-frame-log` CSV with the times the machine
# did not run: the gaps in a system-wide `perf record -a -e cpu-clock` trace. A CPU that runs
# anything, the idle loop included, is sampled every period (0.25 ms in
# attribute-frame-spikes.sh), so a CPU without a sample for longer than `min_gap_ms` did not run
# at all: on a VM, the host had taken that virtual CPU away. Two kinds of such time hold a frame up:
# - no CPU ran (the whole machine was away);
# - the CPU that was running one of the frame's own tasks (`frame_tasks`: the UI thread, llvmpipe's
#   rasterizers, the X server) was away, that task with it: the guest cannot move a task off a
#   CPU that it thinks is running it.
# A frame that ran for no more than threshold_ms once that time is taken out is "explained".
#
#   awk -f frame-silences.awk -v threshold_ms=16 [-v min_gap_ms=1] [-v period_ms=0.25] \
#     [-v frame_tasks=REGEX] SAMPLES FRAMES.csv
# SAMPLES: one sample per line, `perf script -F comm,tid,cpu,time` (COMM TID [CPU] TIME:), its
# time in seconds on the frame log's clock (CLOCK_MONOTONIC: `perf record -k CLOCK_MONOTONIC`),
# in time order. Lines of the time alone are taken too (then only "no CPU ran" is seen).
# frame_tasks: the comms of the tasks a frame waits for (default: keyscope, llvmpipe-N, Xvfb).
# A gap is counted from one sampling period after its last sample (a CPU could have run for up
# to a period unsampled), so the time away errs short.
# Prints one line per frame longer than threshold_ms (frame 0, which builds caches, is left out)
# with what the CPUs ran in it (the busiest tasks, sampled ms summed over the CPUs; "swapper" is
# the idle loop), then "slow frames N explained M".
BEGIN {
  FS = ","
  if (threshold_ms == "") threshold_ms = 16
  if (min_gap_ms == "") min_gap_ms = 1
  if (period_ms == "") period_ms = 0.25
  if (frame_tasks == "") frame_tasks = "^(keyscope|llvmpipe-[0-9]+|Xvfb)$"
  silences = 0
  aways = 0
  samples = 0
  max_cpu = 0
}

# The samples. silence_*: no CPU sampled; away_*: one CPU, which had been running a frame task.
FILENAME == ARGV[1] {
  n = split($0, field, " ")
  if (n == 0) next
  t = field[n]
  sub(/:$/, "", t)
  t += 0
  task = ""
  cpu = ""
  if (n >= 4) {  # COMM TID [CPU] TIME: (a comm may hold spaces)
    cpu = field[n - 1]
    gsub(/[\[\]]/, "", cpu)
    cpu = cpu + 0
    for (i = 1; i <= n - 3; ++i) task = task (i > 1 ? " " : "") field[i]
  }
  if (samples > 0 && (t - last_any) * 1000 > min_gap_ms) {
    silence_start[silences] = last_any + period_ms / 1000
    silence_end[silences] = t
    ++silences
  }
  if (cpu != "") {
    if (cpu > max_cpu) max_cpu = cpu
    if ((cpu in last_on) && (t - last_on[cpu]) * 1000 > min_gap_ms && last_task[cpu] ~ frame_tasks) {
      away_start[aways] = last_on[cpu] + period_ms / 1000
      away_end[aways] = t
      away_cpu[aways] = cpu
      away_task[aways] = last_task[cpu]
      ++aways
    }
    last_on[cpu] = t
    last_task[cpu] = task
  }
  if (samples == 0 || t > last_any) last_any = t
  sample_time[samples] = t
  sample_task[samples] = task
  ++samples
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
  # Every interval of either kind, cut to the frame; their union is the time the host took.
  pieces = 0
  silent = 0
  for (g = 0; g < silences; ++g) {
    a = silence_start[g] > from ? silence_start[g] : from
    b = silence_end[g] < to ? silence_end[g] : to
    if (b > a) { piece_start[pieces] = a; piece_end[pieces] = b; ++pieces; silent += (b - a) * 1000 }
  }
  split("", away_ms)
  split("", away_as)
  for (g = 0; g < aways; ++g) {
    a = away_start[g] > from ? away_start[g] : from
    b = away_end[g] < to ? away_end[g] : to
    if (b > a) {
      piece_start[pieces] = a; piece_end[pieces] = b; ++pieces
      away_ms[away_cpu[g]] += (b - a) * 1000
      away_as[away_cpu[g]] = away_task[g]
    }
  }
  taken = union_ms(pieces)
  away_text = ""
  for (c = 0; c <= max_cpu; ++c)
    if (c in away_ms) away_text = away_text sprintf("; CPU %d away %.2f ms while running %s", c, away_ms[c], away_as[c])
  ++slow
  if (ms - taken <= threshold_ms) ++explained
  pending = ("run_pending" in column) ? ($column["run_pending"] == 1 ? ", run on" : "") : ""
  printf "frame %d (%s%s): %.2f ms, the host took %.2f ms of it (no CPU ran: %.2f ms%s): %.2f ms ran%s\n",
         $1, $2, pending, ms, taken, silent, away_text, ms - taken, busiest_tasks(from, to)
}

# The length in ms of the union of intervals piece_start/piece_end[0 .. count-1].
function union_ms(count,    i, j, a, b, total, end) {
  for (i = 1; i < count; ++i) {  # insertion sort by start: a frame holds a handful
    a = piece_start[i]; b = piece_end[i]
    for (j = i - 1; j >= 0 && piece_start[j] > a; --j) { piece_start[j + 1] = piece_start[j]; piece_end[j + 1] = piece_end[j] }
    piece_start[j + 1] = a; piece_end[j + 1] = b
  }
  total = 0
  end = -1
  for (i = 0; i < count; ++i) {
    if (piece_start[i] > end) { total += piece_end[i] - piece_start[i]; end = piece_end[i] }
    else if (piece_end[i] > end) { total += piece_end[i] - end; end = piece_end[i] }
  }
  return total * 1000
}

# "; ran: TASK MS, ..." for the samples in [from, to), the busiest first, at most four tasks; ""
# when the samples name no task.
function busiest_tasks(from, to,    lo, hi, mid, i, k, names, count, listed, best, top, out) {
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
    for (i = 0; i < k; ++i) if (!(names[i] in listed) && (best < 0 || count[names[i]] > count[names[best]])) best = i
    listed[names[best]] = 1
    out = out (top ? ", " : "; ran: ") sprintf("%s %.2f", names[best], count[names[best]])
  }
  return out
}

END {
  if (failed) exit 1
  printf "slow frames %d explained %d\n", slow, explained
}
