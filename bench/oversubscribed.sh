#!/usr/bin/env bash
# Lockstep runs on a machine whose cores are oversubscribed by busy loops: each scenario launched
# RUNS times in a row (four processes over Fast DDS) beside LOOPS_PER_CORE busy loops per core,
# and each run's trace.csv and inputs.csv compared byte for byte with `roadrig run`'s. A false
# alarm (a live process taken for dead) fails a run. Prints one line per run and a tally; exit 0
# only when every run completed identical.
# usage: bench/oversubscribed.sh [BUILD_DIR [RUNS [LOOPS_PER_CORE]]]   (from the source root)
set -euo pipefail
build=${1:-build}
runs=${2:-10}
per_core=${3:-3}
export SKIP_DEFAULT_XML=1
work=$(mktemp -d)
hogs=()
cleanup() {
  for h in "${hogs[@]:-}"; do [ -n "$h" ] && kill "$h" 2> /dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
domain=$((200 + $$ % 30))
scenarios=(scenarios/paper/step.yaml scenarios/paper/pit.yaml scenarios/paper/random_C.yaml
           scenarios/dlc_closed_loop_60kph.yaml)
for sc in "${scenarios[@]}"; do
  name=$(basename "$sc" .yaml)
  "$build/bin/roadrig" run "$sc" --out "$work/ref_$name" --quiet > /dev/null
done
loops=$(( $(nproc) * per_core ))
for _ in $(seq 1 "$loops"); do
  sh -c 'while :; do :; done' &
  hogs+=($!)
done
echo "$loops busy loops on $(nproc) cores; $runs runs of each scenario"
good=0
bad=0
for sc in "${scenarios[@]}"; do
  name=$(basename "$sc" .yaml)
  for i in $(seq 1 "$runs"); do
    out="$work/$name.$i"
    start=$(date +%s.%N)
    if "$build/bin/roadrig" launch "$sc" --out "$out" --domain "$domain" --run-id "o$$x$i" \
        --quiet > "$work/launch.log" 2>&1 \
        && cmp -s "$work/ref_$name/trace.csv" "$out/trace.csv" \
        && cmp -s "$work/ref_$name/inputs.csv" "$out/inputs.csv"; then
      verdict=identical
      good=$((good + 1))
    else
      verdict="FAILED: $(grep -h "error" "$out"/logs/*.log 2> /dev/null | head -n 2 | tr '\n' ' ')"
      bad=$((bad + 1))
    fi
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" -v n="$name" -v i="$i" -v v="$verdict" \
      'BEGIN { printf "%s run %d: %.1f s, %s\n", n, i, b - a, v }'
    rm -rf "$out"
  done
done
echo "$good of $((good + bad)) runs identical to roadrig run beside $loops busy loops"
[ "$bad" -eq 0 ]
