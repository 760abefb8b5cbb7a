#!/usr/bin/env bash
# Tests a controller (a driver process of your own) in CI with roadrig (docs/ci.md): the plant,
# the road and the monitor of roadrig, your controller in the driver's role, and the recording
# judged against the scenario's expect block. Exit 0 when every expectation holds, 1 when one
# fails or a process failed, 2 on bad usage. JUnit XML in OUT/junit.xml for the CI's test view.
#
# usage: test_controller.sh [SCENARIO] [OUT]
#   CONTROLLER  the command that starts your controller (run by sh -c), given in its environment:
#                 ROADRIG_DOMAIN, ROADRIG_RUN_ID      where to join
#                 ROADRIG_HASH, ROADRIG_STEPS, ROADRIG_STEP_NS
#                                                      the parameter hash, N and h_x in ns
#                                                      (roadrig describe SCENARIO --json)
#               default: roadrig's own driver (the scenario's path follower)
#   ROADRIG     the roadrig binary (default: roadrig on PATH)
#   DOMAIN      the DDS domain id (default 0); RUN_ID (default ci-$$)
set -euo pipefail
HERE=$(cd "$(dirname "$0")" && pwd)
SCENARIO=${1:-$HERE/lane_change.yaml}
OUT=${2:-results/ci}
ROADRIG=${ROADRIG:-roadrig}
DOMAIN=${DOMAIN:-0}
RUN_ID=${RUN_ID:-ci-$$}
CONTROLLER=${CONTROLLER:-"exec $(printf '%q ' "$ROADRIG" driver "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN_ID")"}

mkdir -p "$OUT/logs"
# What a controller of another author needs to join (docs/protocol.md).
"$ROADRIG" describe "$SCENARIO" --json > "$OUT/describe.json" || exit 2
read -r ROADRIG_HASH ROADRIG_STEPS ROADRIG_STEP_NS < <(python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
print(d["parameter_hash_sha256"], d["exchange_steps"], d["exchange_step_ns"])' "$OUT/describe.json") \
  || exit 2
export ROADRIG_DOMAIN=$DOMAIN ROADRIG_RUN_ID=$RUN_ID ROADRIG_HASH ROADRIG_STEPS ROADRIG_STEP_NS

# Every process started here is stopped here, whatever happens.
pids=()
cleanup() { for p in "${pids[@]:-}"; do [ -n "$p" ] && kill "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
start() {  # start NAME CMD...: in the background, its log in OUT/logs/NAME.log
  local name=$1; shift
  "$@" > "$OUT/logs/$name.log" 2>&1 &
  pids+=($!)
}
start plant "$ROADRIG" plant "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN_ID"
start road "$ROADRIG" road "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN_ID"
start monitor "$ROADRIG" monitor "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN_ID" --out "$OUT" --quiet
start controller sh -c "$CONTROLLER"
failed=0
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" || { echo "a process failed (exit $?): see $OUT/logs/" >&2; failed=1; }
  pids[$i]=""
done
[ "$failed" = 0 ] || exit 1
# The judgement: each expectation with its value, JUnit XML for the CI.
"$ROADRIG" check "$OUT" --junit "$OUT/junit.xml"
