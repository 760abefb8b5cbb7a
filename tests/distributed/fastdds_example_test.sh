#!/usr/bin/env bash
# The example driver on Fast DDS (examples/fastdds_driver), built as another project builds it:
# roadrig installed into a prefix, the example configured with find_package(roadrig) from there
# and nothing of the source tree; it takes the driver's role of the closed-loop lane change, the
# run ends, and the plant's inputs.csv holds exactly the commands it says it sent.
# usage: fastdds_example_test.sh BUILD_DIR SOURCE_DIR WORK DOMAIN
set -euo pipefail
BUILD=$1 SRC=$2 WORK=$3 DOMAIN=$4
export SKIP_DEFAULT_XML=1
rm -rf "$WORK"; mkdir -p "$WORK"; cd "$WORK"
pids=()
cleanup() { for p in "${pids[@]:-}"; do [ -n "$p" ] && kill -9 "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; for f in "$WORK"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 5 "$f"; }; done; exit 1; }

cmake --install "$BUILD" --prefix "$WORK/prefix" > install.log || fail "cmake --install"
P="$WORK/prefix"
# Out of the source tree, as a user's copy of the example would be.
cp -r "$SRC/examples/fastdds_driver" "$WORK/example"
cmake -S "$WORK/example" -B "$WORK/example/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$P" > configure.log 2>&1 || fail "configure: $(tail -n 20 configure.log)"
cmake --build "$WORK/example/build" > build.log 2>&1 || fail "build: $(tail -n 20 build.log)"
grep -q "$P/share/roadrig/qos/local.xml" "$WORK/example/build/build.ninja" \
  || fail "the example does not use the installed QoS file"
DRIVER="$WORK/example/build/fastdds_driver"

SCENARIO="$P/share/roadrig/scenarios/dlc_closed_loop_60kph.yaml"
R="$P/bin/roadrig"
"$R" describe "$SCENARIO" --json > describe.json
read -r hash steps step_ns < <(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["parameter_hash_sha256"], d["exchange_steps"], d["exchange_step_ns"])' describe.json)
RUN="f$$"
for role in plant road monitor; do
  extra=(); [ "$role" = monitor ] && extra=(--out "$WORK/dist" --quiet)
  "$R" "$role" "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN" "${extra[@]}" > "$role.log" 2>&1 &
  pids+=($!)
done
"$DRIVER" "$DOMAIN" "$RUN" "$hash" "$steps" "$step_ns" "$WORK/sent.txt" > fastdds_driver.log 2>&1 &
pids+=($!)
for p in "${pids[@]}"; do wait "$p" || fail "a process failed (pid $p)"; done
pids=()
grep -q "the plant ended the run" fastdds_driver.log || fail "the driver did not see the end"
"$SRC/tests/distributed/sent_equals_inputs.py" sent.txt dist/inputs.csv "$steps" "Fast DDS example driver" \
  || fail "inputs.csv is not what the driver sent"
python3 - dist/summary.json <<'PY' || fail "the record of who steered"
import json, sys
rec = json.load(open(sys.argv[1]))["recording"]
assert rec["steering_source"] == "external" and rec["road_source"] == "scenario", rec
o = rec["driver_owners"]
assert len(o) == 1 and o[0]["driver"]["name"] == "fastdds_driver", o
PY
# The recording replays: the plant integrated what it recorded.
"$R" replay "$WORK/dist" > replay.log 2>&1 || fail "replay: $(tail -n 3 replay.log)"
echo PASS
