#!/usr/bin/env bash
# How long this machine's cores go missing: busy threads, one per core, each reading the clock in
# a tight loop and counting the gaps between two readings (time the thread did not run: the
# kernel's interrupts, or on a VM the host taking the virtual CPU away). Run it on one core, then
# on all of them: on the 2-core VM of docs/performance.md one busy core saw no gap over 1 ms in
# 10 s, two busy cores saw 2-4 ms gaps several times a second, which is what the viewer's frames
# meet while a background run keeps every core busy.
#   scripts/measure-cpu-stalls.sh [SECONDS] [CORES]   (defaults: 10, every core)
set -euo pipefail
seconds=${1:-10}
cores=${2:-$(nproc)}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/stalls.cpp" <<'CPP'
#include <pthread.h>
#include <sched.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>
int main(int argc, char** argv) {
  const double seconds = std::atof(argv[1]);
  const int cores = std::atoi(argv[2]);
  std::vector<std::thread> threads;
  std::vector<char> lines(static_cast<std::size_t>(cores) * 160);
  for (int core = 0; core < cores; ++core)
    threads.emplace_back([&, core] {
      cpu_set_t set;
      CPU_ZERO(&set);
      CPU_SET(core, &set);
      pthread_setaffinity_np(pthread_self(), sizeof set, &set);
      using Clock = std::chrono::steady_clock;
      const auto start = Clock::now();
      auto last = start;
      int over_half = 0, over_1 = 0, over_2 = 0, over_4 = 0;
      double longest = 0;
      for (;;) {
        const auto now = Clock::now();
        const double gap = std::chrono::duration<double, std::milli>(now - last).count();
        last = now;
        over_half += gap > 0.5, over_1 += gap > 1, over_2 += gap > 2, over_4 += gap > 4;
        if (gap > longest) longest = gap;
        if (std::chrono::duration<double>(now - start).count() > seconds) break;
      }
      std::snprintf(&lines[static_cast<std::size_t>(core) * 160], 160,
                    "core %d: gaps over 0.5 ms %d, over 1 ms %d, over 2 ms %d, over 4 ms %d; longest %.2f ms", core,
                    over_half, over_1, over_2, over_4, longest);
    });
  for (auto& thread : threads) thread.join();
  for (int core = 0; core < cores; ++core) std::puts(&lines[static_cast<std::size_t>(core) * 160]);
}
CPP
c++ -O2 -pthread "$work/stalls.cpp" -o "$work/stalls"
echo "$cores busy core(s), $seconds s:"
"$work/stalls" "$seconds" "$cores"
