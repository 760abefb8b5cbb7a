#!/usr/bin/env bash
# Real-time mode on this machine: SECONDS (60) of simulated time at the 1 kHz exchange rate with
# the four processes (roadrig launch --clock realtime), with real time's default scheduling
# (SCHED_FIFO 80 and locked memory, where permitted) and with --normal-scheduler, each without and
# with a CPU hog (one busy process per core). Reports, from the plant's account in summary.json,
# deadline misses (also per 100 000 steps), the lateness against the absolute deadline (p50, p99,
# max), late input samples and the compute time of a step; the hog runs also as ratios against the
# run without it.
# usage: bench/realtime_bench.sh [BUILD_DIR] [SECONDS] [SCENARIO]   (from the source root)
set -euo pipefail
build=${1:-build}
seconds=${2:-60}
scenario=${3:-scenarios/paper/random_C.yaml}
export SKIP_DEFAULT_XML=1
work=$(mktemp -d)
hogs=()
trap 'for p in "${hogs[@]:-}"; do [ -n "$p" ] && kill "$p" 2>/dev/null; done; rm -rf "$work"' EXIT
domain=$((200 + $$ % 30))
echo "$scenario, $seconds s at 1 kHz, $(nproc) CPUs, $(uname -r)"
for mode in normal default; do
  for hog in no yes; do
    if [ "$hog" = yes ]; then
      for i in $(seq 1 "$(nproc)"); do (while :; do :; done) & hogs+=($!); done
    fi
    out="$work/${mode}_$hog"
    flags=()
    [ "$mode" = normal ] && flags=(--normal-scheduler)
    "$build/bin/roadrig" launch "$scenario" --clock realtime --set "duration_s=$seconds" \
      "${flags[@]}" --quiet \
      --out "$out" --domain "$domain" --run-id "rb$$" > "$work/launch.log" 2>&1 \
      || echo "  (launch exit $?: $(tail -n 4 "$work/launch.log" | tr '\n' ' '))"
    for p in "${hogs[@]:-}"; do [ -n "$p" ] && kill "$p" 2>/dev/null; done
    hogs=()
    grep -h "real time:" "$out/logs/plant.log" | sed 's/.*real time:/  plant at/' || true
    python3 - "$out/summary.json" "$mode" "$hog" "$work/base_$mode.json" <<'PY'
import json, os, sys
path, mode, hog, base_path = sys.argv[1:5]
p = json.load(open(path))["plant"]
l, c = p["lateness_us"], p["step_compute_us"]
late = sum(i["late"] for i in p["inputs"].values())
sched = "default" if mode == "default" else "--normal-scheduler"
per = 1e5 * p['deadline_misses'] / max(1, p['steps'])
print(f"  {sched:18s} hog {hog:3s}: {p['steps']} steps, deadline misses {p['deadline_misses']} "
      f"({per:.1f} per 100 000 steps), "
      f"lateness p50 {l['p50']:.0f} us, p99 {l['p99']:.0f} us, max {l['max']:.0f} us; "
      f"late inputs {late}; step compute p99 {c['p99']:.0f} us")
if hog == "no":
    json.dump(p, open(base_path, "w"))
else:
    b = json.load(open(base_path))["lateness_us"]
    print(f"  {'':18s}   hog / no hog: lateness p50 {l['p50'] / b['p50']:.2f}x, "
          f"p99 {l['p99'] / b['p99']:.2f}x, max {l['max'] / b['max']:.2f}x")
PY
  done
done
