#!/usr/bin/env bash
# The README's test command (and .ci/run): set everything up, then the whole suite through ctest;
# then the hardening part (docs/testing.md):
# - the whole suite again, every test, built with ASan + UBSan (build-sanitize/, g++ -O1, no
#   NDEBUG; the renderer, the viewer and their OSMesa, Xvfb and golden-picture tests included;
#   only keyscope_bench is left out: it is not part of ctest). UBSan is built with
#   -fno-sanitize-recover, so any report ends its test with a failure; so does any leak.
#   Leaks of foreign libraries: Mesa's OSMesa is suppressed by module (tests/sanitize/lsan.supp,
#   given to every test in LSAN_OPTIONS by tests/CMakeLists.txt), and window tests keep Mesa's
#   DRI driver loaded to the end (tests/sanitize/keep_gl_driver_loaded.sh). Nothing of our code
#   is suppressed: tests/sanitize/ checks a deliberate leak of ours is still reported and fails.
# - the threaded tests built with ThreadSanitizer (build-tsan/, g++ -O1): the viewer state's runs
#   in the background (test_viewer_state: ordering, cancellation, a load or the end during a run),
#   the worker pool (test_base) and the BVH reader's two-thread rows (test_motion, whose
#   BvhReaderPaths tests force that path on small inputs). Only those targets are built; any
#   report fails.
# - every fuzzer for a short fixed time plus a replay of the corpus (build-fuzz/, clang).
# KEYSCOPE_QUICK=1 stops after the first ctest (for local runs).
set -euo pipefail
cd "$(dirname "$0")/.."
KEYSCOPE_CMAKE_ARGS="-DKEYSCOPE_WERROR=ON ${KEYSCOPE_CMAKE_ARGS:-}" scripts/setup.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
[ "${KEYSCOPE_QUICK:-0}" = 1 ] && exit 0

started=$SECONDS
# -O1 keeps the sanitizer build and its run short; no NDEBUG, so assertions are on too.
cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1 \
  -DKEYSCOPE_SANITIZE=ON -DKEYSCOPE_BUILD_VIEWER=ON -DKEYSCOPE_BUILD_BENCH=OFF >/dev/null
cmake --build build-sanitize --parallel "$(nproc)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-sanitize --output-on-failure --parallel "$(nproc)"
echo "test: sanitizer build and suite took $((SECONDS - started)) s"

started=$SECONDS
cmake -S . -B build-tsan -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE=-O1 \
  -DKEYSCOPE_TSAN=ON -DKEYSCOPE_BUILD_VIEWER=ON -DKEYSCOPE_BUILD_BENCH=OFF >/dev/null
cmake --build build-tsan --parallel "$(nproc)" --target test_viewer_state test_base test_motion
for test in build-tsan/tests/app/test_viewer_state build-tsan/tests/base/test_base build-tsan/tests/motion/test_motion; do
  TSAN_OPTIONS=halt_on_error=1:abort_on_error=1:second_deadlock_stack=1 "$test"
done
echo "test: thread sanitizer build and tests took $((SECONDS - started)) s"

started=$SECONDS
scripts/fuzz.sh --seconds "${KEYSCOPE_FUZZ_SECONDS:-25}"
echo "test: fuzzers (build, replay, runs) took $((SECONDS - started)) s"
