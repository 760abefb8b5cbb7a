#!/usr/bin/env bash
# Lockstep steps per second of the distributed runtime (roadrig launch) for an open-loop and a
# closed-loop scenario, against a plain Fast DDS round trip between two processes measured in the
# same run. usage: bench/distributed_bench.sh [BUILD_DIR]   (from the source root)
set -euo pipefail
build=${1:-build}
export SKIP_DEFAULT_XML=1
qos=deploy/qos/local.xml
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
domain=$((200 + $$ % 30))
"$build/bin/pingpong" pong "$domain" pp "$qos" 5000 & pong=$!
rt=$("$build/bin/pingpong" ping "$domain" pp "$qos" 5000)
wait "$pong"
echo "$rt"
per_s=$(echo "$rt" | awk '/per second/ { print $NF }')
for sc in scenarios/paper/step.yaml scenarios/dlc_closed_loop_60kph.yaml; do
  start=$(date +%s.%N)
  "$build/bin/roadrig" launch "$sc" --out "$work/out" --domain "$domain" --run-id "b$$" > /dev/null
  end=$(date +%s.%N)
  # The plant's own figure: from start to end of the lockstep loop (no start-up, no discovery).
  loop=$(grep -o "lockstep loop [0-9.]* s ([0-9]* steps/s)" "$work/out/logs/plant.log")
  s=$(echo "$loop" | awk -F'[( ]' '{ print $(NF-1) }')
  awk -v s="$s" -v a="$start" -v b="$end" -v rt="$per_s" -v sc="$sc" -v loop="$loop" 'BEGIN {
    printf "%s: %s = %.2f x (1 / round trip) = %.1fx real time at 1 ms; launch to exit %.2f s\n",
           sc, loop, s / rt, s / 1000, b - a }'
done
