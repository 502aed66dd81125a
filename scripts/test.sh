#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's test command: installs, builds, runs every test (ctest), then rebuilds the C++ unit
# tests under AddressSanitizer + UndefinedBehaviorSanitizer in build-asan/ and runs them once more.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"

"$root/scripts/setup.sh"
ctest --test-dir "$root/build" --output-on-failure -j "$jobs"

echo "== unit tests under ASan + UBSan ==" >&2
cmake -S "$root" -B "$root/build-asan" -DCMAKE_BUILD_TYPE=Debug -DFLUIDISE_SANITIZE=ON \
  -DFLUIDISE_BUILD_PYTHON=OFF -DFLUIDISE_BENCH=OFF
cmake --build "$root/build-asan" -j "$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir "$root/build-asan" --output-on-failure -j "$jobs" -L unit
