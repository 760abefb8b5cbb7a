#!/usr/bin/env bash
# Many runs at once on one domain: RUNS launches of SCENARIO (four processes each, distinct run
# ids) started together on one DDS domain, each trace.csv and inputs.csv compared byte for byte
# with `roadrig run`'s (no cross-talk), and the aggregate lockstep throughput (the exchange steps
# of every run over the wall time from the first launch to the last exit) against one run alone,
# measured first in the same invocation.
# usage: bench/many_runs.sh [BUILD_DIR [RUNS [SCENARIO [DOMAINS]]]]   (from the source root)
#   DOMAINS: 1 (default) puts every run on one domain; RUNS spreads them one per domain.
set -euo pipefail
build=${1:-build}
runs=${2:-64}
scenario=${3:-scenarios/paper/pit.yaml}
domains=${4:-1}
export SKIP_DEFAULT_XML=1
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]:-}"; do [ -n "$p" ] && kill "$p" 2> /dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
base_domain=$((100 + $$ % 30))
"$build/bin/roadrig" run "$scenario" --out "$work/ref" --quiet > /dev/null
steps=$(python3 -c "import json; print(json.load(open('$work/ref/summary.json'))['plant']['steps'])" 2>/dev/null \
  || python3 -c "import json; s = json.load(open('$work/ref/summary.json')); print(round(s['resolved']['duration_s'] / s['resolved']['exchange_step_s']))" 2>/dev/null \
  || echo 0)
now() { date +%s.%N; }
launch() {  # launch N DOMAIN: one run in the background
  "$build/bin/roadrig" launch "$scenario" --out "$work/run$1" --domain "$2" --run-id "many$$-$1" \
    --quiet --barrier-timeout-s 120 ${EXTRA:-} > "$work/launch$1.log" 2>&1 &
  pids+=($!)
}
# One run alone: the baseline.
t0=$(now); launch 0 "$base_domain"; wait "${pids[0]}"; t1=$(now); pids=()
alone=$(python3 -c "print($t1 - $t0)")
t0=$(now)
for i in $(seq 1 "$runs"); do
  d=$base_domain; [ "$domains" != 1 ] && d=$((base_domain + i))
  launch "$i" "$d"
done
failed=0
for i in $(seq 1 "$runs"); do
  wait "${pids[$((i - 1))]}" || { failed=$((failed + 1)); echo "run $i failed: $(grep -h error "$work/run$i/logs/"*.log 2> /dev/null | head -n 2 | tr '\n' ' ')"; }
done
t1=$(now); pids=()
identical=0
for i in $(seq 1 "$runs"); do
  if cmp -s "$work/ref/trace.csv" "$work/run$i/trace.csv" && cmp -s "$work/ref/inputs.csv" "$work/run$i/inputs.csv"; then
    identical=$((identical + 1))
  fi
done
python3 - "$runs" "$identical" "$failed" "$alone" "$t0" "$t1" "$work/run0/summary.json" "$domains" "$scenario" <<'PY'
import json, sys
runs, identical, failed = map(int, sys.argv[1:4])
alone, t0, t1 = map(float, sys.argv[4:7])
steps = json.load(open(sys.argv[7]))["plant"]["steps"]
domains = "one domain" if sys.argv[8] == "1" else "one domain each"
wall = t1 - t0
print(f"{sys.argv[9]}, {steps} exchange steps a run, {runs} runs at once on {domains}")
print(f"  one run alone: {alone:.2f} s wall = {steps / alone:.0f} steps/s (launch to exit)")
print(f"  {runs} at once: {wall:.2f} s wall, {identical} of {runs} traces identical to roadrig run, "
      f"{failed} failed; aggregate {runs * steps / wall:.0f} steps/s = "
      f"{runs * steps / wall / (steps / alone):.2f} x one run alone")
PY
[ "$identical" = "$runs" ]
