#!/usr/bin/env bash
# Lockstep steps per second across three hosts made of network namespaces (tests/lab/lab_test.sh:
# plant, road and driver, monitor on hosts of their own, over UDP), with and without 10 % packet
# loss at one host, against the four processes on one host (roadrig launch), measured in the same
# run, RUNS times each. Root only. The figure is the plant's own: its lockstep loop, start to end.
# usage: bench/lab_bench.sh [BUILD_DIR [RUNS [SCENARIO]]]   (from the source root)
set -euo pipefail
build=${1:-build}
runs=${2:-3}
sc=${3:-scenarios/paper/pit.yaml}
export SKIP_DEFAULT_XML=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
bin=$(cd "$build/bin" && pwd)/roadrig
src=$(pwd)
domain=$((220 + $$ % 9))
rate() { sed -n 's/.*lockstep loop [0-9.]* s (\([0-9]*\) steps\/s).*/\1/p' "$1"; }
for i in $(seq 1 "$runs"); do
  "$bin" launch "$sc" --out "$work/one" --domain "$domain" --run-id "b$$x$i" --quiet > /dev/null
  one=$(rate "$work/one/logs/plant.log")
  tests/lab/lab_test.sh "$bin" "$src" "$work/ns" "$domain" same "$src/$sc" > /dev/null
  hosts=$(rate "$work/ns/plant.log")
  tests/lab/lab_test.sh "$bin" "$src" "$work/loss" "$domain" loss "$src/$sc" > /dev/null
  loss=$(rate "$work/loss/plant.log")
  awk -v i="$i" -v a="$one" -v b="$hosts" -v c="$loss" 'BEGIN {
    printf "run %d: one host %d steps/s; three hosts %d (%.2f x); three hosts, 10 %% loss at one %d (%.2f x)\n",
           i, a, b, b / a, c, c / a }'
done
