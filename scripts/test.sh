#!/usr/bin/env bash
# The README's test command (and .ci/run): set everything up, then the whole suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
KEYSCOPE_CMAKE_ARGS="-DKEYSCOPE_WERROR=ON ${KEYSCOPE_CMAKE_ARGS:-}" scripts/setup.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)"
