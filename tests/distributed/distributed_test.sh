#!/usr/bin/env bash
# Distributed runs with real processes over real Fast DDS, compared with `roadrig run`.
# usage: distributed_test.sh BIN SOURCE_DIR WORK DOMAIN MODE SCENARIO [FOREIGN_ROAD [FAKE_RUN]]
# Every process this script starts is stopped by it (trap), each call has its own domain id and
# run ids, so that tests can run in parallel.
set -euo pipefail
BIN=$1 SRC=$2 WORK=$3 DOMAIN=$4 MODE=$5 SCENARIO=$6 FOREIGN=${7:-} FAKE=${8:-}
export SKIP_DEFAULT_XML=1
rm -rf "$WORK"
mkdir -p "$WORK"
pids=()
cleanup() { for p in "${pids[@]:-}"; do [ -n "$p" ] && kill -9 "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
RUN="t$$"
QOS="$SRC/deploy/qos/local.xml"
fail() { echo "FAIL: $*" >&2; for f in "$WORK"/logs/*.log "$WORK"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 5 "$f"; }; done; exit 1; }
same() {  # same INPROC DIST [CLOCK]: trace.csv and inputs.csv identical, summary.json too but
          # for the monitor's "recording" section, which must say the recording is complete,
          # and the plant's account ("plant"), which must show nothing late, held or refused
  cmp "$1/trace.csv" "$2/trace.csv" || fail "trace.csv differs ($1 vs $2)"
  cmp "$1/inputs.csv" "$2/inputs.csv" || fail "inputs.csv differs ($1 vs $2)"
  python3 - "$1/summary.json" "$2/summary.json" "${3:-lockstep}" <<'PY' || fail "summary.json differs ($1 vs $2)"
import json, sys
a, b = (open(p).read().splitlines(keepends=True) for p in sys.argv[1:3])
rec = [l for l in b if l.startswith('  "recording": ')]
plant = [l for l in b if l.startswith('  "plant": ')]
assert len(rec) == 1 and '"complete": true' in rec[0], rec
assert a == [l for l in b if l not in rec + plant], "the rest of summary.json differs"
p = json.loads(plant[0].split(": ", 1)[1].rstrip().rstrip(","))
assert p["clock"] == sys.argv[3], p["clock"]
for topic, i in p["inputs"].items():
    assert i["late"] == i["held"] == sum(i["refused"].values()) == 0, (topic, i)
assert p["events_total"] == 0, p["events"]
PY
}
node() {  # node ROLE [ARGS...] &: one process in the background, its log in WORK
  local role=$1; shift
  "$BIN" "$role" "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN" --qos "$QOS" "$@" \
      > "$WORK/$role.log" 2>&1 &
  pids+=($!)
}

check_part_files() {  # the part files of the (last) monitor, which joined late: each a slice of
                      # the full in-process file to its end, the steps before it a gap
  python3 - "$WORK" <<'PY' || fail "the part files: $(ls "$WORK/dist")"
import json, re, sys
work = sys.argv[1]
r = json.load(open(f"{work}/dist/summary.json"))["recording"]
part = r["trace_file"]
joined = int(re.fullmatch(r"trace\.from([0-9]+)\.csv", part).group(1))
assert r["joined_at_step"] == joined > 0 and not r["complete"], r
assert r["topics"]["state"]["problems"][0].startswith("steps 0-"), r["topics"]["state"]
for name in (part, r["inputs_file"]):
    full = open(f"{work}/inproc/{name.split('.')[0]}.csv").read().splitlines()
    got = open(f"{work}/dist/{name}").read().splitlines()
    assert got[0] == full[0], "header"
    start = full.index(got[1])
    assert start > 1 and full[start:start + len(got) - 1] == got[1:], name
    assert start + len(got) - 1 == len(full), f"{name} does not run to the end"
print(f"joined at step {joined}: {part} and {r['inputs_file']} are slices of the full files")
PY
}

"$BIN" run "$SCENARIO" --out "$WORK/inproc" --quiet > /dev/null
shm_before=$(ls /dev/shm 2>/dev/null | sort)  # for the kill tests' clean-up
case "$MODE" in
  launch)
    "$BIN" launch "$SCENARIO" --out "$WORK/dist" --domain "$DOMAIN" --run-id "$RUN" > "$WORK/launch.log" \
      || fail "launch failed"
    same "$WORK/inproc" "$WORK/dist"
    # The live view on launch's output, not a terminal here: plain lines, the last one at 100 %.
    grep -q "^roadrig monitor: t .* 100%  .* steps/s .*x RT  roll .* ay .* m/s^2" "$WORK/launch.log" \
      || fail "no live view lines in launch's output"
    # The status topic: every process reported done with every step of 0..N.
    n=$(sed -n 's/.* done, \([0-9]*\) exchange steps.*/\1/p' "$WORK/dist/logs/plant.log")
    [ -n "$n" ] || fail "the plant's log does not give its number of exchange steps"
    python3 - "$WORK/dist/status.json" "$n" <<'PY' || fail "status.json: $(cat "$WORK/dist/status.json")"
import json, sys
p = json.load(open(sys.argv[1]))["processes"]
n = int(sys.argv[2])
assert sorted(p) == ["driver", "monitor", "plant", "road"], sorted(p)
assert all(s["state"] == "done" for s in p.values()), p
assert all(s["steps_done"] == n + 1 for s in p.values()), (n, p)
t = p["plant"]["step_compute_us"]
assert 0 < t["p50"] <= t["p99"] <= t["max"], t
PY
    ;;
  shm|udp)
    # One transport only: the other taken out of the participant profile.
    QOS="$WORK/qos.xml"
    if [ "$MODE" = shm ]; then drop=roadrig_udp_loopback; else drop=roadrig_shm; fi
    sed "/<userTransports>/,/<\/userTransports>/{/$drop/d}" "$SRC/deploy/qos/local.xml" > "$QOS"
    grep -q "<transport_id>$drop</transport_id>" <(sed -n '/<userTransports>/,/<\/userTransports>/p' "$QOS") \
      && fail "transport not removed"
    "$BIN" launch "$SCENARIO" --out "$WORK/dist" --domain "$DOMAIN" --run-id "$RUN" --qos "$QOS" \
      > "$WORK/launch.log" || fail "launch failed"
    same "$WORK/inproc" "$WORK/dist" ;;
  reverse)
    # The processes started in the reverse order of launch, each a moment after the other.
    node driver; sleep 0.3; node road; sleep 0.3; node plant; sleep 0.3
    node monitor --out "$WORK/dist"
    for p in "${pids[@]}"; do wait "$p" || fail "a process failed"; done
    pids=()
    same "$WORK/inproc" "$WORK/dist" ;;
  hog)
    # The machine loaded by two busy processes (one per core) for the whole run.
    for i in 1 2; do (while :; do :; done) & pids+=($!); done
    "$BIN" launch "$SCENARIO" --out "$WORK/dist" --domain "$DOMAIN" --run-id "$RUN" > "$WORK/launch.log" \
      || fail "launch failed under load"
    same "$WORK/inproc" "$WORK/dist" ;;
  two_runs)
    # Two runs on one domain at the same time, told apart by their run ids (DDS partitions).
    OTHER="$SRC/scenarios/paper/pit.yaml"
    "$BIN" run "$OTHER" --out "$WORK/inproc_other" --quiet > /dev/null
    "$BIN" launch "$SCENARIO" --out "$WORK/dist" --domain "$DOMAIN" --run-id "${RUN}a" > "$WORK/a.log" 2>&1 &
    a=$!; pids+=($a)
    "$BIN" launch "$OTHER" --out "$WORK/dist_other" --domain "$DOMAIN" --run-id "${RUN}b" > "$WORK/b.log" 2>&1 &
    b=$!; pids+=($b)
    wait "$a" || fail "run a failed"
    wait "$b" || fail "run b failed"
    pids=()
    same "$WORK/inproc" "$WORK/dist"
    same "$WORK/inproc_other" "$WORK/dist_other" ;;
  hash)
    # A road started with another scenario (another parameter hash) is refused at the barrier.
    node plant --barrier-timeout-s 20
    "$BIN" road "$SCENARIO" --set vehicle.kf_n_per_m=30000 --domain "$DOMAIN" --run-id "$RUN" \
        --qos "$QOS" > "$WORK/road.log" 2>&1 &
    pids+=($!)
    node driver; node monitor --out "$WORK/dist"
    if wait "${pids[0]}"; then fail "the plant accepted a road of another scenario"; fi
    grep -q "road runs another scenario: its parameter hash [0-9a-f]\{64\}, ours [0-9a-f]\{64\}" \
      "$WORK/plant.log" || fail "the plant's message does not name the road and give both hashes"
    for p in "${pids[@]:1}"; do wait "$p" && fail "a peer exited 0 after the refusal"; done || true
    pids=() ;;
  kill_driver)
    # The driver killed mid-run: the plant names it within 1 s, every process exits, and the trace
    # written so far is a valid prefix of the in-process one.
    node plant; node road; node driver; node monitor --out "$WORK/dist"
    driver=${pids[2]}
    for i in $(seq 1 100); do  # until the run is under way (rows in the trace)
      [ -f "$WORK/dist/trace.csv" ] && [ "$(wc -l < "$WORK/dist/trace.csv")" -gt 20 ] && break
      sleep 0.1
    done
    kill -9 "$driver"
    killed=$(date +%s.%N)
    for i in $(seq 1 250); do  # the plant's error, looked for every 20 ms
      grep -q "failed" "$WORK/plant.log" && break
      sleep 0.02
    done
    named=$(date +%s.%N)
    wait "${pids[0]}" && fail "the plant exited 0 after its driver was killed"
    ended=$(date +%s.%N)
    noticed=$(awk -v a="$killed" -v b="$named" 'BEGIN { printf "%.3f", b - a }')
    elapsed=$(awk -v a="$killed" -v b="$ended" 'BEGIN { printf "%.3f", b - a }')
    echo "plant named the driver $noticed s after the kill and exited after $elapsed s"
    grep -q "driver" "$WORK/plant.log" || fail "the plant's error does not name the driver"
    # The issue's bound is 1 s: the driver's writer liveliness (200 ms lease) and a 300 ms grace
    # decide; measured 0.50-0.56 s to the error and 0.85-0.89 s to the exit (the abort's flush).
    awk -v e="$noticed" 'BEGIN { exit !(e < 1.0) }' || fail "the plant took $noticed s to notice"
    awk -v e="$elapsed" 'BEGIN { exit !(e < 3.0) }' || fail "the plant took $elapsed s to exit"
    for p in "${pids[1]}" "${pids[3]}"; do wait "$p" && true; done
    pids=()
    rows=$(wc -l < "$WORK/dist/trace.csv")
    head -n "$rows" "$WORK/inproc/trace.csv" | cmp - "$WORK/dist/trace.csv" \
      || fail "the partial trace is not a prefix of the full one"
    awk -F, 'NF != 46 { exit 1 }' "$WORK/dist/trace.csv" || fail "a row of the partial trace is broken"
    # The killed process leaves its shared-memory segments behind (DDS_NOTES.md): remove the ones
    # this test made that no live process maps.
    for f in $(comm -13 <(echo "$shm_before") <(ls /dev/shm 2>/dev/null | sort)); do
      grep -qs "/dev/shm/$f" /proc/[0-9]*/maps || rm -f "/dev/shm/$f"
    done ;;
  fake_clean|fake_gap|fake_duplicate|fake_reorder)
    # The monitor against a run whose state topic has a fault injected (tests/distributed/
    # fake_run.cc): the fault counted and named in summary.json, the run marked incomplete.
    fault=${MODE#fake_}
    node monitor --out "$WORK/dist"
    "$FAKE" "$SCENARIO" "$DOMAIN" "$RUN" "$QOS" "$fault" > "$WORK/fake_run.log" 2>&1 \
      || fail "the fake run failed"
    if wait "${pids[0]}"; then code=0; else code=$?; fi
    pids=()
    python3 - "$WORK/dist/summary.json" "$fault" "$code" <<'PY' || fail "the monitor's record of the $fault"
import json, sys
r = json.load(open(sys.argv[1]))["recording"]
fault, code = sys.argv[2], int(sys.argv[3])
st, road, driver = (r["topics"][t] for t in ("state", "road", "driver"))
for t in (road, driver):  # the inputs are clean in every mode
    assert t["gaps"] == t["duplicates"] == t["out_of_order"] == 0 and t["samples"] == 6001, t
want = {"clean": (0, 0, 0, 0), "gap": (1, 5, 0, 0), "duplicate": (0, 0, 1, 0),
        "reorder": (0, 0, 0, 1)}[fault]
got = (st["gaps"], st["missing_steps"], st["duplicates"], st["out_of_order"])
assert got == want, (fault, got, st)
note = {"clean": None, "gap": "steps 100-104 missing", "duplicate": "step 200 twice",
        "reorder": "step 300 after step 301"}[fault]  # a reordering leaves no gap
assert st["problems"] == ([note] if note else []), st["problems"]
assert r["complete"] == (fault == "clean"), r
assert (code == 0) == (fault == "clean"), ("exit code", code)
PY
    if [ "$fault" != clean ]; then
      grep -q "incomplete: state" "$WORK/monitor.log" || fail "the monitor's error does not name the topic"
    fi ;;
  monitor_killed)
    # The monitor SIGKILLed mid-run: trace.csv and inputs.csv parse and are exact prefixes of the
    # in-process ones (rows flushed as written).
    node monitor --out "$WORK/dist"; node plant; node road; node driver
    for i in $(seq 1 200); do
      [ -f "$WORK/dist/trace.csv" ] && [ "$(wc -l < "$WORK/dist/trace.csv")" -gt 100 ] && break
      sleep 0.05
    done
    kill -9 "${pids[0]}"
    wait "${pids[0]}" 2>/dev/null || true
    for p in "${pids[@]:1}"; do kill -9 "$p" 2>/dev/null || true; done
    pids=()
    for f in trace.csv inputs.csv; do
      rows=$(wc -l < "$WORK/dist/$f")
      [ "$rows" -gt 1 ] || fail "$f: nothing recorded before the kill"
      [ "$(tail -c 1 "$WORK/dist/$f" | od -An -c | tr -d ' ')" = '\n' ] || fail "$f ends in a broken row"
      head -n "$rows" "$WORK/inproc/$f" | cmp - "$WORK/dist/$f" || fail "$f is not a prefix of the full one"
      echo "$f: $rows lines at the kill, a prefix of the full $(wc -l < "$WORK/inproc/$f")"
    done
    for f in $(comm -13 <(echo "$shm_before") <(ls /dev/shm 2>/dev/null | sort)); do
      grep -qs "/dev/shm/$f" /proc/[0-9]*/maps || rm -f "/dev/shm/$f"
    done ;;
  late_monitor)
    # A run that does not wait for its monitor (monitor: optional); the monitor joins late and
    # records from where it joined into part files: each a contiguous slice of the in-process
    # file, the steps before it a gap in summary.json, the recording incomplete.
    LATE=(--set monitor=optional --set duration_s=30)
    "$BIN" run "$SCENARIO" "${LATE[@]}" --out "$WORK/inproc" --quiet > /dev/null
    node plant "${LATE[@]}"; node road "${LATE[@]}"; node driver "${LATE[@]}"
    sleep 1  # the run under way without a monitor (30000 steps: about 3 s here)
    node monitor "${LATE[@]}" --out "$WORK/dist"
    for p in "${pids[@]:0:3}"; do wait "$p" || fail "a process of the run failed"; done
    if wait "${pids[3]}"; then fail "the late monitor called its recording complete"; fi
    pids=()
    check_part_files ;;
  nan_road)
    # A road that sends a NaN height at step 2500: never integrated, counted as refused (kind nan)
    # and named in the plant's log (topic, step, field); the policy holds the last good sample
    # for that step and the run goes on. With on_missing: stop, the run ends there instead.
    node plant; node driver; node monitor --out "$WORK/dist"
    "$FOREIGN" "$SCENARIO" 'road={type: smooth}' "$DOMAIN" "$RUN" "$QOS" 2500 > "$WORK/road.log" 2>&1 &
    pids+=($!)
    wait "${pids[0]}" || fail "the plant failed on a refused sample"
    wait "${pids[1]}" || fail "the driver failed"
    wait "${pids[3]}" || fail "the road failed"
    wait "${pids[2]}" && fail "the monitor recorded a NaN on the road topic as complete"
    pids=()
    grep -q "road: step 2500: u_m\[0\] = nan is not a finite number; refused, not integrated" \
      "$WORK/plant.log" || fail "the plant's log does not name the topic, step and field: $(cat "$WORK/plant.log")"
    python3 - "$WORK/dist/summary.json" <<'PY' || fail "the plant's account of the NaN"
import json, sys
p = json.load(open(sys.argv[1]))["plant"]
road = p["inputs"]["road"]
assert road["refused"] == {"nan": 1, "inf": 0, "range": 0, "past": 0, "future": 0, "run_id": 0}, road
assert road["held"] == 1 and road["max_hold_steps"] == 1 and road["late"] == 0, road
assert [(e["step"], e["kind"], e["peer"]) for e in p["events"]] == [(2500, "hold_began", "road")], p["events"]
PY
    # The same sample under on_missing: stop: the run ends at step 2500, the trace a prefix.
    rm -rf "$WORK/dist"; RUN="${RUN}s"
    STOP=(--set input_policy.on_missing=stop)
    node plant "${STOP[@]}"; node driver "${STOP[@]}"; node monitor "${STOP[@]}" --out "$WORK/dist"
    "$FOREIGN" "$SCENARIO" 'road={type: smooth}' "$DOMAIN" "$RUN" "$QOS" 2500 "${STOP[@]}" > "$WORK/road.log" 2>&1 &
    pids+=($!)
    if wait "${pids[0]}"; then fail "the plant integrated past a refused sample under on_missing: stop"; fi
    grep -q "road: step 2500: its sample was refused; the input policy (on_missing: stop) ends the run" \
      "$WORK/plant.log" || fail "the plant's error does not name the policy: $(cat "$WORK/plant.log")"
    for p in "${pids[@]:1}"; do wait "$p" && fail "a peer exited 0 after the stop"; done || true
    pids=()
    rows=$(wc -l < "$WORK/dist/trace.csv")
    [ "$rows" -le 251 ] || fail "rows past step 2500 in the trace"
    head -n "$rows" "$WORK/inproc/trace.csv" | cmp - "$WORK/dist/trace.csv" \
      || fail "the trace is not a prefix of the full one" ;;
  interrupt)
    # Ctrl-C to roadrig launch mid-run: passed on, every process stops at once (not at the end of
    # its run), the launch exits 1, and the trace so far is a prefix of the full one.
    LONG=(--set duration_s=600)
    "$BIN" run "$SCENARIO" "${LONG[@]}" --out "$WORK/inproc" --quiet > /dev/null
    "$BIN" launch "$SCENARIO" "${LONG[@]}" --out "$WORK/dist" --domain "$DOMAIN" --run-id "$RUN" \
      --quiet > "$WORK/launch.log" 2>&1 &
    pids+=($!)
    for i in $(seq 1 200); do
      [ -f "$WORK/dist/trace.csv" ] && [ "$(wc -l < "$WORK/dist/trace.csv")" -gt 100 ] && break
      sleep 0.05
    done
    kill -INT "${pids[0]}"
    start=$(date +%s.%N)
    if wait "${pids[0]}"; then fail "an interrupted launch exited 0"; fi
    pids=()
    elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
    echo "every process stopped $elapsed s after the Ctrl-C"
    awk -v e="$elapsed" 'BEGIN { exit !(e < 5.0) }' || fail "the processes took $elapsed s to stop"
    for role in plant road driver monitor; do
      grep -q "failed: stopped" "$WORK/dist/logs/$role.log" || fail "the $role did not stop: $(tail -n 2 "$WORK/dist/logs/$role.log")"
    done
    rows=$(wc -l < "$WORK/dist/trace.csv")
    head -n "$rows" "$WORK/inproc/trace.csv" | cmp - "$WORK/dist/trace.csv" \
      || fail "the interrupted trace is not a prefix of the full one" ;;
  monitor_restart)
    # The monitor stopped (SIGTERM) mid-run and started again: the new one records from where it
    # joined, as a late joiner does, and the run goes on without it in between (60 s simulated:
    # about 7 s here, time enough for the second monitor to join).
    LATE=(--set monitor=optional --set duration_s=60)
    "$BIN" run "$SCENARIO" "${LATE[@]}" --out "$WORK/inproc" --quiet > /dev/null
    node monitor "${LATE[@]}" --out "$WORK/dist"
    node plant "${LATE[@]}"; node road "${LATE[@]}"; node driver "${LATE[@]}"
    sleep 1.5
    kill -TERM "${pids[0]}"
    if wait "${pids[0]}"; then fail "a stopped monitor exited 0"; fi
    grep -q "failed: stopped" "$WORK/monitor.log" || fail "the stopped monitor did not say so"
    mv "$WORK/monitor.log" "$WORK/monitor1.log"
    node monitor "${LATE[@]}" --out "$WORK/dist"
    for p in "${pids[@]:1:3}"; do wait "$p" || fail "a process of the run failed"; done
    if wait "${pids[4]}"; then fail "the restarted monitor called its recording complete"; fi
    pids=()
    check_part_files ;;
  replay)
    # A distributed recording replayed in one process: identical; tampered, it fails at the step
    # and column of the first difference.
    "$BIN" launch "$SCENARIO" --out "$WORK/dist" --domain "$DOMAIN" --run-id "$RUN" --quiet \
      > "$WORK/launch.log" || fail "launch failed"
    grep -q "steps/s" "$WORK/launch.log" && fail "a live view in spite of --quiet"
    "$BIN" replay "$WORK/dist" > "$WORK/replay.log" 2>&1 || fail "replay of an honest recording: $(cat "$WORK/replay.log")"
    grep -q "identical" "$WORK/replay.log" || fail "replay did not say identical"
    cp -r "$WORK/dist" "$WORK/tampered"
    # delta of step 3005 nudged: the first trace row it reaches is that of step 3010 (rows every
    # 10 exchange steps; the state at 3006 depends on the sample of 3005 already).
    awk -F, -v OFS=, 'NR == 3007 { $11 = $11 + 1e-9 } { print }' "$WORK/dist/inputs.csv" \
      > "$WORK/tampered/inputs.csv"
    if "$BIN" replay "$WORK/tampered" > "$WORK/replay_tampered.log" 2>&1; then
      fail "replay accepted a tampered inputs.csv"
    fi
    grep -q "differs at step 3010 (t = 3.01[0-9]* s), column" "$WORK/replay_tampered.log" \
      || fail "replay named the wrong step: $(cat "$WORK/replay_tampered.log")"
    cp "$WORK/dist/inputs.csv" "$WORK/tampered/inputs.csv"
    sed -i '402s/^\([^,]*\),\([^,]*\),/\1,7,/' "$WORK/tampered/trace.csv"  # X of row 400
    if "$BIN" replay "$WORK/tampered" > "$WORK/replay_tampered.log" 2>&1; then
      fail "replay accepted a tampered trace.csv"
    fi
    grep -q "differs at step 4000 .*column X: recorded 7," "$WORK/replay_tampered.log" \
      || fail "replay named the wrong cell: $(cat "$WORK/replay_tampered.log")" ;;
  foreign_road)
    # The road replaced by a publisher of another profile (a pit) that joins the same run: the
    # plant's trace follows the topic, row for row the in-process run with that road.
    PIT='road={type: pit, side: right, entry_s: 0.50037, depth_m: 0.05, ramp_m: 1.5, flat_m: 4.5}'
    "$BIN" run "$SCENARIO" --set "$PIT" --out "$WORK/inproc_pit" --quiet > /dev/null
    node plant; node driver; node monitor --out "$WORK/dist"
    "$FOREIGN" "$SCENARIO" "$PIT" "$DOMAIN" "$RUN" "$QOS" > "$WORK/foreign_road.log" 2>&1 &
    pids+=($!)
    for p in "${pids[@]}"; do wait "$p" || fail "a process failed"; done
    pids=()
    cmp "$WORK/inproc_pit/trace.csv" "$WORK/dist/trace.csv" || fail "the trace does not follow the topic"
    cmp -s "$WORK/inproc/trace.csv" "$WORK/dist/trace.csv" && fail "the plant ignored the topic" ;;
  *) fail "unknown mode $MODE" ;;
esac
echo "PASS $MODE $(basename "$SCENARIO")"
