#!/usr/bin/env bash
# Lockstep steps per second of the distributed runtime (roadrig launch) for an open-loop and a
# closed-loop scenario, against a plain Fast DDS round trip between two processes measured in the
# same run, REPEAT (5) times each, the round trip measured again before each launch; then the
# medians of the ratios. usage: bench/distributed_bench.sh [BUILD_DIR [REPEAT]]   (from the source
# root)
set -euo pipefail
build=${1:-build}
repeat=${2:-5}
export SKIP_DEFAULT_XML=1
qos=deploy/qos/local.xml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
domain=$((200 + $$ % 30))
ratios="$work/ratios"
for i in $(seq 1 "$repeat"); do
for sc in scenarios/paper/step.yaml scenarios/dlc_closed_loop_60kph.yaml; do
  "$build/bin/pingpong" pong "$domain" pp "$qos" 5000 & pong=$!
  rt=$("$build/bin/pingpong" ping "$domain" pp "$qos" 5000)
  wait "$pong"
  per_s=$(echo "$rt" | awk '/per second/ { print $NF }')
  mean=$(echo "$rt" | awk '/: mean/ { print $5 }')
  start=$(date +%s.%N)
  "$build/bin/roadrig" launch "$sc" --out "$work/out" --domain "$domain" --run-id "b$$" > /dev/null
  end=$(date +%s.%N)
  # The plant's own figure: from start to end of the lockstep loop (no start-up, no discovery).
  loop=$(grep -o "lockstep loop [0-9.]* s ([0-9]* steps/s)" "$work/out/logs/plant.log")
  s=$(echo "$loop" | awk -F'[( ]' '{ print $(NF-1) }')
  awk -v s="$s" -v a="$start" -v b="$end" -v rt="$per_s" -v sc="$sc" -v loop="$loop" -v m="$mean" -v i="$i" 'BEGIN {
    printf "%d %s: round trip %s us; %s = %.2f x (1 / round trip) = %.1fx real time at 1 ms; launch to exit %.2f s\n",
           i, sc, m, loop, s / rt, s / 1000, b - a }'
  echo "$sc $(awk -v s="$s" -v rt="$per_s" 'BEGIN { print s / rt, s / 1000 }')" >> "$ratios"
done
done
python3 - "$ratios" <<'PY'
import statistics, sys
rows = {}
for line in open(sys.argv[1]):
    sc, ratio, rt_factor = line.split()
    rows.setdefault(sc, []).append((float(ratio), float(rt_factor)))
for sc, v in rows.items():
    print(f"median of {len(v)}, {sc}: {statistics.median(r for r, _ in v):.2f} x (1 / round trip), "
          f"{statistics.median(f for _, f in v):.1f}x real time at 1 ms")
PY
