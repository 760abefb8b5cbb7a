#!/usr/bin/env bash
# The monitor's memory over a long run: RSS of the monitor process sampled every 5 s through a
# one-hour simulated run at 1 kHz (3.6 million exchange steps of random_C, all four processes,
# lockstep), reported against its RSS 30 s into the same run.
# usage: bench/monitor_memory.sh [BUILD_DIR] [DURATION_S]   (from the source root; ~10 min here)
# It writes about 1 GB of trace.csv and inputs.csv into a temporary folder, removed at the end.
set -euo pipefail
build=${1:-build}
duration=${2:-3600}
export SKIP_DEFAULT_XML=1
work=$(mktemp -d)
trap 'kill $launch 2>/dev/null || true; rm -rf "$work"' EXIT
run="mem$$"
"$build/bin/roadrig" launch scenarios/paper/random_C.yaml --set duration_s="$duration" \
  --out "$work/out" --domain $((200 + $$ % 30)) --run-id "$run" --quiet > "$work/launch.log" &
launch=$!
monitor=""
for i in $(seq 1 100); do
  monitor=$(pgrep -f "roadrig monitor .*--run-id $run" | head -1 || true)
  [ -n "$monitor" ] && break
  sleep 0.1
done
[ -n "$monitor" ] || { echo "no monitor process"; exit 1; }
start=$(date +%s)
samples="$work/rss.txt"
while kill -0 "$monitor" 2>/dev/null; do
  rss=$(awk '/^VmRSS/ { print $2 }' "/proc/$monitor/status" 2>/dev/null || true)
  rows=$(( $( (wc -l < "$work/out/trace.csv") 2>/dev/null || echo 1) - 1 ))
  [ -n "$rss" ] && echo "$(( $(date +%s) - start )) $rss $rows" >> "$samples"
  sleep 5
done
wait "$launch" || { echo "the run failed:"; cat "$work/launch.log"; exit 1; }
# Baseline: the RSS 30 s into the run (start-up and discovery done), from the same run.
awk -v d="$duration" '
  base == 0 && $1 >= 30 { base = $2; base_t = $1 }
  { if ($2 > max) max = $2; last = $2; t = $1; rows = $3 }
  END {
    if (base == 0) { base = last; base_t = t }
    printf "monitor RSS over a %d s simulated run (%d samples, %d s wall, %d trace rows):\n", d, NR, t, rows
    printf "  at %d s %.1f MiB (baseline), at the end %.1f MiB, max %.1f MiB; max / baseline = %.3f\n",
           base_t, base / 1024, last / 1024, max / 1024, max / base
  }' "$samples"
grep -o '"complete": [a-z]*' "$work/out/summary.json"
