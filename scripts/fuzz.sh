#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets into build-fuzz/ (clang, ASan + UBSan, libraries instrumented for
# coverage) and runs each for a bounded time. Usage: scripts/fuzz.sh [seconds per target, 60]
# The committed seed corpus fuzz/corpus/<target>/ is copied to fuzz-corpus-tmp/<target>/ (ignored
# by git), where new inputs accumulate; crash inputs go to build-fuzz/artifacts/<target>/.
# Exit status 1 if a crash is not inside HDF5 itself (each artifact is replayed and triaged).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
build="$root/build-fuzz"
san="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g -O1"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$san" -DFLUIDISE_FUZZ=ON -DBUILD_TESTING=OFF \
  -DFLUIDISE_BUILD_PYTHON=OFF -DFLUIDISE_BENCH=OFF >/dev/null
cmake --build "$build" -j1 --target fuzz_liggghts fuzz_snapshot

# fuzz_snapshot runs HDF5 (not instrumented) on hostile files. Two settings make ASan judge
# HDF5-internal behaviour as a release build would, without hiding bugs of ours:
#  - allocator_may_return_null=1: HDF5 mallocs sizes read from corrupted headers (e.g. 270 TB in
#    H5HL_protect) and handles the NULL; our own allocations are bounded by the reader and
#    would surface as an uncaught std::bad_alloc;
#  - full malloc stacks (fast_unwind_on_malloc=0), so that the suppressions of leaks inside
#    HDF5's own error paths (fuzz/lsan.supp) match those call chains only.
asan_liggghts="detect_leaks=1"
asan_snapshot="detect_leaks=1:allocator_may_return_null=1:fast_unwind_on_malloc=0"

# fuzz_snapshot runs in fork mode and goes on after a crash, because HDF5 1.10.8 itself crashes
# on some hostile files; every artifact is then replayed and triaged below.
extra_liggghts=""
extra_snapshot="-fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1"

status=0
for target in liggghts snapshot; do
  corpus="$root/fuzz-corpus-tmp/$target"
  artifacts="$build/artifacts/$target"
  mkdir -p "$corpus" "$artifacts"
  cp -n "$root/fuzz/corpus/$target/"* "$corpus/" 2>/dev/null || true
  echo "== fuzz_$target for ${seconds} s ==" >&2
  asan="asan_$target"
  extra="extra_$target"
  # shellcheck disable=SC2086
  ASAN_OPTIONS="${!asan}" LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp" \
    UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$build/bin/fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$artifacts/" ${!extra} "$corpus" || true

  # Triage: replay each artifact; the first stack frame outside the sanitizer runtime and libc
  # says whose bug it is. Only HDF5-internal ones are tolerated (reported, not fixable here).
  for a in "$artifacts"/*; do
    [ -f "$a" ] || continue
    log="$a.log"
    ASAN_OPTIONS="${!asan}" LSAN_OPTIONS="suppressions=$root/fuzz/lsan.supp" \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 timeout 120 "$build/bin/fuzz_$target" -timeout=10 "$a" >"$log" 2>&1 && continue
    # first frame in HDF5 or in our sources (sanitizer, libc and libFuzzer frames skipped)
    frame="$(grep -E '^ +#[0-9]+ 0x' "$log" | grep -E 'libhdf5|'"$root"'/(analysis|fuzz)/' | head -1)"
    case "$frame" in
      *libhdf5*) echo "fuzz_$target: HDF5-internal: $(basename "$a"): $(grep -m1 -E 'ERROR|SUMMARY' "$log")" >&2 ;;
      "") if grep -q 'timeout' "$log"; then echo "fuzz_$target: timeout: $(basename "$a") (see $log)" >&2; status=1
          else echo "fuzz_$target: replays clean: $(basename "$a")" >&2; fi ;;
      *) echo "fuzz_$target: CRASH IN OUR CODE: $(basename "$a"): $frame" >&2; status=1 ;;
    esac
  done
done
exit $status
