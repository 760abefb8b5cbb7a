#!/usr/bin/env bash
# What DDS Security costs (docs/security.md), in one run: the closed-loop lane change in lockstep
# (steps/s of the plant's loop) and a real-time run (deadline misses and lateness of the plant's
# account), each without and with --security, RUNS times alternately; the secured figures also
# as ratios against the unsecured ones of the same run.
# usage: bench/security_bench.sh [BUILD_DIR] [RUNS] [REALTIME_SECONDS]   (from the source root)
set -euo pipefail
build=${1:-build}
runs=${2:-3}
seconds=${3:-20}
export SKIP_DEFAULT_XML=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
domain=$((200 + $$ % 30))
bin="$build/bin/roadrig"
"$bin" security init "$work/lab" > /dev/null
echo "security bench: $runs runs each, $(nproc) CPUs, $(uname -r), $(date -u +%Y-%m-%d)"
for i in $(seq 1 "$runs"); do
  for mode in open secured; do
    sec=()
    [ "$mode" = secured ] && sec=(--security "$work/lab")
    "$bin" launch scenarios/dlc_closed_loop_60kph.yaml "${sec[@]}" --quiet --out "$work/cl_${mode}_$i" \
      --domain "$domain" --run-id "sb$$" > /dev/null 2>&1 || echo "  closed loop $mode $i failed"
    "$bin" launch scenarios/paper/random_C.yaml --clock realtime --set "duration_s=$seconds" \
      "${sec[@]}" --quiet --out "$work/rt_${mode}_$i" --domain "$domain" --run-id "sr$$" \
      > /dev/null 2>&1 || echo "  real time $mode $i failed"
  done
done
python3 - "$work" "$runs" <<'PY'
import json, re, statistics, sys
work, runs = sys.argv[1], int(sys.argv[2])
def loop(path):
    m = re.search(r"lockstep loop [0-9.]+ s \(([0-9]+) steps/s\)", open(path).read())
    return int(m.group(1)) if m else None
fig = {}
for mode in ("open", "secured"):
    sps = [loop(f"{work}/cl_{mode}_{i}/logs/plant.log") for i in range(1, runs + 1)]
    rt = [json.load(open(f"{work}/rt_{mode}_{i}/summary.json"))["plant"] for i in range(1, runs + 1)]
    fig[mode] = {
        "sps": statistics.median([s for s in sps if s]),
        "misses": statistics.median([p["deadline_misses"] for p in rt]),
        "p50": statistics.median([p["lateness_us"]["p50"] for p in rt]),
        "p99": statistics.median([p["lateness_us"]["p99"] for p in rt]),
    }
    f = fig[mode]
    print(f"  {mode:8s} closed loop {f['sps']:.0f} steps/s (median of {runs}); real time: "
          f"deadline misses {f['misses']:.0f}, lateness p50 {f['p50']:.0f} us, p99 {f['p99']:.0f} us")
o, s = fig["open"], fig["secured"]
print(f"  secured / open: closed-loop steps/s {s['sps'] / o['sps']:.2f}x, lateness p50 "
      f"{s['p50'] / o['p50']:.2f}x, p99 {s['p99'] / o['p99']:.2f}x")
PY
