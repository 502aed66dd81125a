#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# scripts/reference_run.sh refuses to start a run when build/python's copy of the package differs from
# yade_engine/python (old code beside the new script): exit 2, a message
# naming both, nothing of the run written; with the same package it goes on, and a run killed in its
# deposition is resumed, not started again, and carried as its compact copy. Run on a scratch tree holding a copy of the script, so that no
# real run can start; bad options are refused the same way.
# usage: bash tests/column/reference_run_guard.sh SOURCE_DIR SCRATCH_DIR
set -u
src="$1"
tmp="$2"
rm -rf "$tmp"
mkdir -p "$tmp/scripts" "$tmp/yade_engine/python/fluidise" "$tmp/build/python/fluidise/__pycache__"
cp "$src/scripts/reference_run.sh" "$tmp/scripts/"
echo "new = 1" > "$tmp/yade_engine/python/fluidise/steady.py"
echo "old = 1" > "$tmp/build/python/fluidise/steady.py"
touch "$tmp/build/python/fluidise/_fluidise.so" "$tmp/build/python/fluidise/__pycache__/steady.pyc"
fail=0
err="$(bash "$tmp/scripts/reference_run.sh" "$tmp/out" "$tmp/docs" 2>&1)"; rc=$?
if [ $rc -ne 2 ] || ! grep -q "build/python/fluidise differs from yade_engine/python/fluidise" <<< "$err" \
   || [ -e "$tmp/out" ] || [ -e "$tmp/docs" ]; then
  echo "FAIL stale copy: exit $rc, $err"; fail=1
else
  echo "ok   stale copy refused: $err"
fi
# the same package in both (compiled module and caches aside): the guard lets it through; a finished run
# (summary.json in OUT) is then only copied to DOCS. Its report replaces DOCS's report files (an old
# figure goes), the carried copy and the partial report go, and everything else in DOCS stays.
echo "new = 1" > "$tmp/build/python/fluidise/steady.py"
mkdir -p "$tmp/out/figures" "$tmp/docs/figures" "$tmp/docs/partial" "$tmp/docs/carry" "$tmp/docs/dry" "$tmp/docs/short-stages"
for f in summary.txt summary.json stages.csv layers.csv figures/a.png; do echo x > "$tmp/out/$f"; done
for f in summary.json figures/old.png partial/summary.json carry/stage.json dry/dry.json short-stages/summary.json notes.md; do
  echo old > "$tmp/docs/$f"
done
err="$(bash "$tmp/scripts/reference_run.sh" "$tmp/out" "$tmp/docs" 2>&1)"; rc=$?
if [ $rc -ne 0 ] || [ "$(cat "$tmp/docs/summary.json")" != x ] || [ ! -f "$tmp/docs/figures/a.png" ] \
   || [ -e "$tmp/docs/figures/old.png" ] || [ -e "$tmp/docs/partial" ] || [ -e "$tmp/docs/carry" ] \
   || [ ! -f "$tmp/docs/dry/dry.json" ] || [ ! -f "$tmp/docs/short-stages/summary.json" ] || [ ! -f "$tmp/docs/notes.md" ] \
   || ls -d "$tmp"/docs.* > /dev/null 2>&1; then
  echo "FAIL same package: exit $rc, $err; docs: $(cd "$tmp/docs" && find . | sort | tr '\n' ' ')"; fail=1
else
  echo "ok   same package: the finished run's report copied, the rest of DOCS kept ($err)"
fi
# a run killed in its deposition (checkpoint/deposit.json, no dry state yet) is resumed, never started
# again over its directory: the resume fails here (the scratch tree has no column script), OUT stays
mkdir -p "$tmp/killed/checkpoint"
echo '{}' > "$tmp/killed/checkpoint/deposit.json"
err="$(bash "$tmp/scripts/reference_run.sh" "$tmp/killed" "$tmp/killed-docs" 2>&1)"; rc=$?
if [ $rc -eq 0 ] || [ ! -f "$tmp/killed/checkpoint/deposit.json" ]; then
  echo "FAIL killed in the deposition: exit $rc, OUT: $(cd "$tmp/killed" 2>/dev/null && find . | sort | tr '\n' ' ')"; fail=1
else
  echo "ok   killed in the deposition: resumed, its directory kept (exit $rc without a column script)"
fi
# --carry of a run in its dry stages carries its deposit.json and the compact copy it names, not YADE's
# save; without OUT, the run is made from that carried copy and resumed (which fails here, as above)
cp "$src/yade_engine/python/fluidise/carry.py" "$tmp/build/python/fluidise/"
cp "$src/yade_engine/python/fluidise/carry.py" "$tmp/yade_engine/python/fluidise/"
cat > "$tmp/killed/checkpoint/deposit.json" <<'JSON'
{"scene": "deposit_0002.bin.gz", "state": "deposit_0002.npz", "in_dry": {"index": 0, "stage": "deposition", "checks": [[2000, 0.5, 10, 1e-6]]}}
JSON
echo npz > "$tmp/killed/checkpoint/deposit_0002.npz"
echo save > "$tmp/killed/checkpoint/deposit_0002.bin.gz"
err="$(bash "$tmp/scripts/reference_run.sh" --carry "$tmp/killed" "$tmp/killed-docs" 2>&1)"; rc=$?
carried="$(cd "$tmp/killed-docs/carry" 2>/dev/null && find . -type f | sort | tr '\n' ' ')"
if [ $rc -ne 0 ] || [ "$carried" != "./checkpoint/deposit.json ./checkpoint/deposit_0002.npz " ]; then
  echo "FAIL --carry in the deposition: exit $rc, $err; carried: $carried"; fail=1
else
  echo "ok   --carry in the deposition: $carried($err)"
fi
err="$(bash "$tmp/scripts/reference_run.sh" "$tmp/carried-in" "$tmp/killed-docs" 2>&1)"; rc=$?
made="$(cd "$tmp/carried-in" 2>/dev/null && find . -type f | sort | tr '\n' ' ')"
if [ $rc -eq 0 ] || [ "$made" != "./checkpoint/deposit.json ./checkpoint/deposit_0002.npz " ]; then
  echo "FAIL a run carried in its deposition, without OUT: exit $rc, OUT: $made; $err"; fail=1
else
  echo "ok   a run carried in its deposition, without OUT: made from the carried copy ($made), resumed (exit $rc without a column script)"
fi
for args in "--bogus" "--set" "--checkpoint-every" "--stages"; do
  err="$(bash "$tmp/scripts/reference_run.sh" $args 2>&1)"; rc=$?
  if [ $rc -ne 2 ] || ! grep -q "\[reference\]" <<< "$err"; then
    echo "FAIL $args: exit $rc, $err"; fail=1
  else
    echo "ok   $args refused: $err"
  fi
done
exit $fail
