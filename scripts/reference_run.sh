#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The reference column: the paper's 17,607 grains at the converged setting of the convergence
# study (scripts/fluidisation_column.py --preset reference; its estimate is printed first). Resumable:
# run it again after an interruption and it continues from the last checkpoint: a stage's, the dry
# state's, or the deposition's in progress (--resume). Without a run in OUT it starts from the compact dry state
# kept in DOCS/dry (checkpoint/dry.json + dry.npz, ~1/4 of YADE's save; --dry-from), if there is one,
# which skips the deposition (~2 h here). With --keep-dry it only copies OUT's dry state, once the run has
# one, to DOCS/dry (for the repository; it makes dry.npz first if the run predates it). When the run has
# finished, its summary, stage and layer tables and figures are copied to DOCS (default docs/reference/).
#
# With --partial it only reports the stages OUT has completed so far, while the run goes on (it reads the
# run, never writes to it): the report (fluidise.column_report --partial, marked partial, no onset values
# before a stage has lifted the bed off) goes to DOCS/partial, for the repository. A run the coupler's
# guards stop (exit status 1, OUT/stopped.json: the Mach limit, NaN, a grain leaving the lattice) gets
# that report too, which says where and why it stopped; the script then exits with status 1.
#
# With --set KEY=VALUE (repeatable) a fresh run gets these parameters on top of the preset (a resumed run
# keeps its own). A variant of the reference bed goes to its own OUT and DOCS, e.g. the same bed between
# frictionless walls: --set mu_wall=0.0 results/reference-wall0 docs/reference-wall0. Since only its friction
# differs, it starts from the same dry state and does its friction stage again (--dry-from's re-friction).
# Between periodic sides (--set lateral=periodic) it deposits its own bed (a dry state between walls does
# not fit a periodic cell), or starts from its own DOCS/dry once it has one.
# --stages LIST (the column script's) replaces the preset's stages of a fresh run.
#
# --checkpoint-every SECONDS is passed on (the column script's default: 1800).
#
# With --carry it does what --partial does and also keeps in DOCS/carry what the run needs to go on from
# its last compact state (a completed stage, or a stage in progress past its ramp) on another machine,
# where OUT is gone (fluidise.carry: that state, the reference snapshot, the analysis of the completed
# stages, the samples up to that state; ~14 MB for the reference run; commit it). A run still in its dry
# stages is carried as its dry stage in progress (deposit.json and its compact copy, ~5 MB; no report:
# there is no stage yet); stop the run first if its deposit.json names no compact copy (a run started by
# an older column: the copy is made here from its YADE save). Without a run in OUT, a DOCS/carry is where
# the run goes on from (before DOCS/dry), after a fluid spin-up; the report takes the earlier stages'
# analysis from it (fluidise analyse --prior).
#
# usage: nohup bash scripts/reference_run.sh [--keep-dry | --partial | --carry] [--set KEY=VALUE ...]
#          [--stages LIST] [--checkpoint-every SECONDS] [OUT] [DOCS] > reference.log 2>&1 &
#        (default OUT results/reference, DOCS docs/reference)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
keep_dry=0
partial=0
carry=0
sets=()
every=()
stages=()
periodic=0
while [ $# -gt 0 ]; do
  case "$1" in
    --keep-dry) keep_dry=1; shift ;;
    --partial) partial=1; shift ;;
    --carry) partial=1; carry=1; shift ;;
    --checkpoint-every) [ $# -ge 2 ] || { echo "[reference] --checkpoint-every needs SECONDS" >&2; exit 2; }
      every=(--checkpoint-every "$2"); shift 2 ;;
    --stages) [ $# -ge 2 ] || { echo "[reference] --stages needs LIST" >&2; exit 2; }
      stages=(--stages "$2"); shift 2 ;;
    --set) [ $# -ge 2 ] || { echo "[reference] --set needs KEY=VALUE" >&2; exit 2; }
      [ "$2" = lateral=periodic ] && periodic=1
      sets+=(--set "$2"); shift 2 ;;
    --*) echo "[reference] unknown option $1" >&2; exit 2 ;;
    *) break ;;
  esac
done
out="${1:-$root/results/reference}"
docs="${2:-$root/docs/reference}"
script="$root/scripts/fluidisation_column.py"

keep_dry_state() {  # OUT's dry state -> DOCS/dry/checkpoint (written to a temporary name, renamed)
  local ck="$out/checkpoint"
  [ -f "$ck/dry.json" ] || { echo "[reference] $ck has no dry state yet" >&2; return 1; }
  [ -f "$ck/dry.npz" ] || yade -n -x "$root/scripts/compact_dry_state.py" "$out"
  local tmp="$docs/dry.tmp.$$"
  rm -rf "$tmp"
  mkdir -p "$tmp/checkpoint" "$docs"
  cp "$ck/dry.json" "$ck/dry.npz" "$tmp/checkpoint/"
  rm -rf "$docs/dry"
  mv "$tmp" "$docs/dry"
  echo "[reference] dry state kept in $docs/dry" >&2
}

keep_report() {  # $1 a report directory (summary, tables, figures) -> $2, written to a temporary name, renamed
  local tmp="$2.tmp.$$"
  rm -rf "$tmp"
  mkdir -p "$tmp/figures"
  cp "$1"/summary.txt "$1"/summary.json "$1"/stages.csv "$1"/layers.csv "$tmp"/
  cp "$1"/figures/*.png "$tmp"/figures/
  rm -rf "$2"
  mv "$tmp" "$2"
}

if [ "$keep_dry" = 1 ]; then
  keep_dry_state
  exit $?
fi
pyenv=(env "PYTHONPATH=$root/build/python${PYTHONPATH:+:$PYTHONPATH}" "FLUIDISE_CLI=${FLUIDISE_CLI:-$root/build/bin/fluidise}")
partial_report() {  # the report of OUT's completed stages (in $1, a temporary directory) -> DOCS/partial
  "${pyenv[@]}" /usr/bin/python3 -m fluidise.column_report "$out" --partial "$1"
  mkdir -p "$docs"
  keep_report "$1" "$docs/partial"
  echo "[reference] partial report of $out in $docs/partial" >&2
}
run_column() {  # the column script; a run its guards stopped (exit 1, OUT/stopped.json) also gets DOCS/partial
  local status=0
  yade -j2 -n -x "$script" "$@" || status=$?
  if [ "$status" = 1 ] && [ -f "$out/stopped.json" ]; then
    local report
    report="$(mktemp -d)"
    partial_report "$report"
    rm -rf "$report"
    echo "[reference] the run stopped ($out/stopped.json): the report of its completed stages is in $docs/partial" >&2
  fi
  return "$status"
}
in_dry_stages() {  # OUT holds a dry stage in progress and nothing further
  [ -f "$out/checkpoint/deposit.json" ] && [ ! -f "$out/checkpoint/dry.json" ] && [ ! -f "$out/checkpoint/stage.json" ] \
    && [ ! -f "$out/checkpoint/meta.json" ]
}
if [ "$carry" = 1 ] && in_dry_stages; then
  if ! /usr/bin/python3 -c 'import json, sys; sys.exit(0 if json.load(open(sys.argv[1])).get("state") else 1)' \
       "$out/checkpoint/deposit.json"; then
    yade -n -x "$root/scripts/compact_dry_state.py" --deposition "$out"
  fi
  "${pyenv[@]}" /usr/bin/python3 -m fluidise.carry out "$out" "$docs/carry"
  exit 0
fi
if [ "$partial" = 1 ]; then
  report="$(mktemp -d)"
  stage="$(mktemp -d)"
  if [ "$carry" = 1 ]; then  # the compact state first: the report then covers at least its stages
    [ -f "$out/checkpoint/stage.json" ] || { echo "[reference] $out has no compact stage state yet" >&2; exit 2; }
    mkdir -p "$stage/checkpoint"
    for attempt in 1 2 3; do  # the run may replace it meanwhile (stage.json names its npz, the older one goes)
      cp "$out/checkpoint/stage.json" "$stage/checkpoint/"
      npz="$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["stage_state"])' "$stage/checkpoint/stage.json")"
      cp "$out/checkpoint/$npz" "$stage/checkpoint/" 2> /dev/null && break
      [ "$attempt" = 3 ] && { echo "[reference] $out/checkpoint/$npz is gone (the run keeps replacing it)" >&2; exit 2; }
      sleep 5
    done
    # its samples (appended to as it runs: fluidise.carry keeps the rows stage.json counts)
    [ ! -f "$out/samples.csv" ] || cp "$out/samples.csv" "$stage/"
  fi
  partial_report "$report"
  if [ "$carry" = 1 ]; then
    "${pyenv[@]}" /usr/bin/python3 -m fluidise.carry out "$stage" "$report/series.json" "$docs/carry"
  fi
  rm -rf "$report" "$stage"
  exit 0
fi
# YADE imports the package from build/python, a copy cmake makes of yade_engine/python: a stale copy
# would run old code beside the new script
if ! diff -rq -x __pycache__ -x "*.so" "$root/yade_engine/python/fluidise" "$root/build/python/fluidise" > /dev/null; then
  echo "[reference] build/python/fluidise differs from yade_engine/python/fluidise: run 'cmake $root/build'" \
       "(or scripts/setup.sh) first" >&2
  exit 2
fi
if [ ! -f "$out/summary.json" ]; then
  if [ -f "$out/checkpoint/meta.json" ] || [ -f "$out/checkpoint/stage.json" ] || [ -f "$out/checkpoint/dry.json" ] \
     || [ -f "$out/checkpoint/deposit.json" ]; then
    run_column --resume "$out" "${every[@]}"
  elif [ -f "$docs/carry/checkpoint/stage.json" ] || [ -f "$docs/carry/checkpoint/deposit.json" ]; then  # a run carried here (--carry) without OUT
    rm -rf "$out"
    "${pyenv[@]}" /usr/bin/python3 -m fluidise.carry in "$docs/carry" "$out"
    run_column --resume "$out" "${every[@]}"
  elif [ -f "$docs/dry/checkpoint/dry.npz" ] || { [ "$periodic" = 0 ] && [ -f "$root/docs/reference/dry/checkpoint/dry.npz" ]; }; then
    dry="$docs/dry"  # its own, or (between walls) a variant's: the reference bed's dry state
    [ -f "$dry/checkpoint/dry.npz" ] || dry="$root/docs/reference/dry"
    rm -rf "$out"
    run_column --preset reference --yes --dry-from "$dry" --out "$out" "${sets[@]}" "${stages[@]}" "${every[@]}"
  else
    rm -rf "$out"
    run_column --preset reference --yes --out "$out" "${sets[@]}" "${stages[@]}" "${every[@]}"
  fi
fi
[ -f "$out/checkpoint/dry.json" ] && keep_dry_state || true
# The final report replaces the report's own files in DOCS, and the carried copy and the partial report,
# which a finished run makes obsolete; whatever else DOCS holds (its dry state, notes, earlier runs'
# reports) stays. Each piece is written to a temporary name and renamed.
tmp="$docs.report.$$"
keep_report "$out" "$tmp"
mkdir -p "$docs"
rm -rf "$docs/carry" "$docs/partial" "$docs/figures"
for f in "$tmp"/*; do mv -f "$f" "$docs/"; done
rmdir "$tmp"
echo "[reference] done: $out; summary, tables and figures in $docs" >&2
