#!/bin/sh
# Runs the four Dragonfly Monte Carlo campaigns (mc/<scenario>.yaml) and writes the combined
# Table 2 (percent of cases meeting each Table 1 requirement) to OUT/table2.md.
# Usage: examples/dragonfly/run_all.sh [RUNS] [OUT] [THREADS]
#   RUNS cases per scenario (default 600), OUT folder (default out/dragonfly_mc), THREADS
#   (default: all cores). DECEL=path/to/decel overrides the binary (default build/release/decel);
#   VARIANT=_multibody runs the multi-body-parachute campaigns (mc/<scenario>_multibody.yaml).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
runs=${1:-600}
out=${2:-$root/out/dragonfly_mc}
threads=${3:-0}
decel=${DECEL:-$root/build/release/decel}
variant=${VARIANT:-}
mkdir -p "$out"
: > "$out/timings.txt"
for s in cbe_primary cbe_backup mpv_primary mpv_backup; do
  start=$(date +%s)
  if [ "$threads" -gt 0 ]; then
    "$decel" mc "$here/mc/$s$variant.yaml" -o "$out/$s" --runs "$runs" --threads "$threads"
  else
    "$decel" mc "$here/mc/$s$variant.yaml" -o "$out/$s" --runs "$runs"
  fi
  echo "$s: $(( $(date +%s) - start )) s" | tee -a "$out/timings.txt"
done
python3 "$here/table2.py" "$out"
