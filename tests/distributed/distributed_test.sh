#!/usr/bin/env bash
# Distributed runs with real processes over real Fast DDS, compared with `roadrig run`.
# usage: distributed_test.sh BIN SOURCE_DIR WORK DOMAIN MODE SCENARIO [FOREIGN_ROAD [FAKE_RUN]]
# Every process this script starts is stopped by it (trap), each call has its own domain id and
# run ids, so that tests can run in parallel.
set -euo pipefail
BIN=$1 SRC=$2 WORK=$3 DOMAIN=$4 MODE=$5 SCENARIO=$6 FOREIGN=${7:-} FAKE=${8:-} CYCLONE_DRIVER=${9:-}
export SKIP_DEFAULT_XML=1
rm -rf "$WORK"
mkdir -p "$WORK"
# Every process runs in WORK (the arguments are absolute paths), so that a process that crashes
# leaves its core there for fail() to show.
cd "$WORK"
ulimit -c unlimited 2>/dev/null || true
pids=()
cleanup() { for p in "${pids[@]:-}"; do [ -n "$p" ] && kill -9 "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
RUN="t$$"
QOS="$SRC/deploy/qos/local.xml"
fail() {  # the message, the tail of every log, which pid was which role, a crash's backtrace
  echo "FAIL: $*" >&2
  for f in "$WORK"/logs/*.log "$WORK"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 5 "$f"; }; done
  [ -f "$WORK/pids" ] && { echo "--- processes"; cat "$WORK/pids"; }
  for c in "$WORK"/core*; do
    [ -f "$c" ] && command -v gdb > /dev/null && gdb -batch -ex "info threads" -ex bt "$BIN" "$c" 2>&1 | tail -n 40
  done
  exit 1
}
same() {  # same INPROC DIST [CLOCK]: trace.csv and inputs.csv identical, summary.json too but
          # for the monitor's "recording" section, which must say the recording is complete,
          # and the plant's account ("plant"), which must show nothing late, held or refused
  cmp "$1/trace.csv" "$2/trace.csv" || fail "trace.csv differs ($1 vs $2)"
  cmp "$1/inputs.csv" "$2/inputs.csv" || fail "inputs.csv differs ($1 vs $2)"
  python3 - "$1/summary.json" "$2/summary.json" "${3:-lockstep}" <<'PY' || fail "summary.json differs ($1 vs $2)"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
rec, p = b.pop("recording", None), b.pop("plant", None)
assert rec is not None and rec["complete"] is True, rec
# json.dumps keeps key order and tells 5 from 5.0 and -0.0 from 0: the rest is the same text
assert json.dumps(a) == json.dumps(b), "the rest of summary.json differs"
assert p["clock"] == sys.argv[3], p["clock"]
for topic, i in p["inputs"].items():
    assert i["late"] == i["held"] == sum(i["refused"].values()) == 0, (topic, i)
assert p["events_total"] == 0, p["events"]
# Provenance: roadrig's own road and driver, the scenario's inputs.
assert rec["steering_source"] == rec["road_source"] == "scenario", rec
assert [o["driver"]["name"] for o in rec["driver_owners"]] == ["roadrig driver"], rec["driver_owners"]
assert [r["name"] for r in rec["road"]] == ["roadrig road"], rec["road"]
PY
}
node() {  # node ROLE [ARGS...] &: one process in the background, its log in WORK
  local role=$1; shift
  "$BIN" "$role" "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN" --qos "$QOS" "$@" \
      > "$WORK/$role.log" 2>&1 &
  pids+=($!)
  echo "$! $role" >> "$WORK/pids"
}
udp_only() {  # QOS without shared memory, for a lockstep test that SIGKILLs a process and times
              # the others: one killed while it held the lock of its shared-memory port leaves it
              # locked, and each send to it then blocks for Fast DDS's 1 s lock timeout (the
              # plant can stall, and its peers take it for dead). Real time runs
              # without shared memory anyway (roadrig_realtime_participant); docs/realtime.md, "Faults in real time".
  QOS="$WORK/qos_udp.xml"
  sed '/<participant profile_name="roadrig_participant">/,/<\/participant>/{/roadrig_shm/d}' \
    "$SRC/deploy/qos/local.xml" > "$QOS"
  grep -q "<transport_id>roadrig_shm</transport_id>" \
    <(sed -n '/<participant profile_name="roadrig_participant">/,/<\/participant>/p' "$QOS") \
    && fail "shared memory not removed"
  return 0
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


wait_line() {  # wait_line FILE REGEX SECONDS: until a line of FILE matches (no busy wait: 50 ms naps)
  local i
  for i in $(seq 1 $(( $3 * 20 ))); do
    grep -q "$2" "$1" 2>/dev/null && return 0
    sleep 0.05
  done
  return 1
}
. "$SRC/tests/wait_rows.sh"  # wait_rows FILE N: until the trace FILE has more than N lines
plant_account() {  # plant_account PYTHON: asserts on p, the "plant" section of the summary
  python3 - "$WORK/dist/summary.json" "$1" <<'PY' || fail "the plant's account: $(grep '"plant"' "$WORK/dist/summary.json")"
import json, sys
s = json.load(open(sys.argv[1]))
p, r = s["plant"], s["recording"]
ev = [(e["kind"], e["peer"]) for e in p["events"]]
exec(sys.argv[2])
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
    sed '/<participant profile_name="roadrig_participant">/,/<\/participant>/{/'"$drop"'/d}' \
      "$SRC/deploy/qos/local.xml" > "$QOS"
    grep -q "<transport_id>$drop</transport_id>" \
      <(sed -n '/<participant profile_name="roadrig_participant">/,/<\/participant>/p' "$QOS") \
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
  run_id_taken)
    # One run per run id. A run on RUN; once it runs the same launch again, then a lone plant,
    # then a launch of another scenario, all on RUN: each is refused (exit 2) naming the plant
    # that holds it, and the first run goes on untouched, byte for byte roadrig run's.
    # The first run must outlast the three refused starts (20 s of simulated time take 3.7 s on
    # a quiet machine): one that has ended before the second launch's monitor hears it leaves
    # that monitor waiting for its own plant, gone already, until it times out instead of
    # naming the run id.
    LONG=(--set duration_s=90)
    "$BIN" run "$SCENARIO" "${LONG[@]}" --out "$WORK/inproc_long" --quiet > /dev/null
    "$BIN" launch "$SCENARIO" "${LONG[@]}" --out "$WORK/dist" --domain "$DOMAIN" --run-id "$RUN" \
      --quiet > "$WORK/victim.log" 2>&1 &
    victim=$!; pids+=($victim)
    # Once it runs (its monitor records): until then, on a busy machine, the "first" run may in
    # fact start second, and rightly be the one refused.
    wait_rows "$WORK/dist/trace.csv" 2 60 || fail "the first run did not start: $(tail -n 3 "$WORK/victim.log")"
    said="run id $RUN is in use on domain $DOMAIN by the plant on $(hostname) (pid [0-9]*) since "
    code=0
    "$BIN" launch "$SCENARIO" "${LONG[@]}" --out "$WORK/second" --domain "$DOMAIN" --run-id "$RUN" \
      --quiet > "$WORK/second.log" 2>&1 || code=$?
    [ "$code" -eq 2 ] || fail "a second launch on the run id exited $code, not 2"
    for role in plant road driver monitor; do
      grep -q "$said" "$WORK/second/logs/$role.log" \
        || fail "the second launch's $role did not say the run id is in use: $(tail -n 1 "$WORK/second/logs/$role.log")"
    done
    code=0
    "$BIN" plant "$SCENARIO" "${LONG[@]}" --domain "$DOMAIN" --run-id "$RUN" --qos "$QOS" \
      > "$WORK/lone.log" 2>&1 || code=$?
    [ "$code" -eq 2 ] || fail "a lone second plant exited $code, not 2: $(tail -n 1 "$WORK/lone.log")"
    grep -q "$said" "$WORK/lone.log" || fail "the lone plant did not say why: $(tail -n 1 "$WORK/lone.log")"
    code=0
    "$BIN" launch "$SRC/scenarios/paper/pit.yaml" --out "$WORK/pit" --domain "$DOMAIN" --run-id "$RUN" \
      --quiet > "$WORK/pit.log" 2>&1 || code=$?
    [ "$code" -eq 2 ] || fail "a launch of another scenario on the run id exited $code, not 2"
    [ -f "$WORK/pit/trace.csv" ] && fail "the refused monitor recorded"
    wait "$victim" || fail "the first run failed: $(tail -n 3 "$WORK/victim.log")"
    pids=()
    same "$WORK/inproc_long" "$WORK/dist" ;;
  cyclone_driver)
    # The example driver on Eclipse Cyclone DDS (examples/cyclone_driver/cyclone_driver.c), given
    # what `roadrig describe --json` says, takes the driver's role of a closed-loop run: the run
    # ends, and the plant's inputs.csv holds exactly the commands it says it sent.
    [ -n "$CYCLONE_DRIVER" ] || { echo "skipped: no Cyclone DDS (deploy/setup --test installs cyclonedds-dev)"; exit 77; }
    "$BIN" describe "$SCENARIO" --json > "$WORK/describe.json"
    read -r hash steps step_ns < <(python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["parameter_hash_sha256"], d["exchange_steps"], d["exchange_step_ns"])' "$WORK/describe.json")
    export CYCLONEDDS_URI="<CycloneDDS><Domain><General><Interfaces><NetworkInterface name=\"lo\" multicast=\"true\"/></Interfaces></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>120</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers><SPDPInterval>0.2s</SPDPInterval></Discovery></Domain></CycloneDDS>"
    node plant; node road; node monitor --out "$WORK/dist" --quiet
    "$CYCLONE_DRIVER" "$DOMAIN" "$RUN" "$hash" "$steps" "$step_ns" "$WORK/sent.txt" > "$WORK/cyclone_driver.log" 2>&1 &
    pids+=($!); echo "$! cyclone_driver" >> "$WORK/pids"
    for p in "${pids[@]}"; do wait "$p" || fail "a process failed (pid $p)"; done
    pids=()
    "$SRC/tests/distributed/sent_equals_inputs.py" "$WORK/sent.txt" "$WORK/dist/inputs.csv" "$steps" "Cyclone DDS driver" \
      || fail "inputs.csv is not what the driver sent"
    python3 - "$WORK/dist/summary.json" <<'PY' || fail "the record of who steered"
import json, sys
rec = json.load(open(sys.argv[1]))["recording"]
assert rec["steering_source"] == "external" and rec["road_source"] == "scenario", rec
o = rec["driver_owners"]
assert len(o) == 1 and o[0]["from_step"] == 0 and o[0]["to_step"] == 8500, o
assert o[0]["driver"] == {"name": "cyclone_driver", "vendor": "roadrig examples",
                          "version": "1", "source": "external"}, o
PY
    ;;
  impostor_road)
    # A road of another profile that claims the run's id and hash, started 0.5 s before the
    # launch: the launch's plant admits its own road, the impostor refuses itself (exit 2) on the
    # start that did not admit it, and the run is byte for byte roadrig run's. An impostor taken
    # in would give part of the run's road, and the run would still exit 0.
    PIT='road={type: pit, side: right, entry_s: 0.50037, depth_m: 0.05, ramp_m: 1.5, flat_m: 4.5}'
    LONG=(--set duration_s=20)
    "$BIN" run "$SCENARIO" "${LONG[@]}" --out "$WORK/inproc20" --quiet > /dev/null
    "$FOREIGN" "$SCENARIO" "$PIT" "$DOMAIN" "$RUN" "$QOS" "${LONG[@]}" > "$WORK/impostor.log" 2>&1 &
    impostor=$!; pids+=($impostor)
    sleep 0.5
    "$BIN" launch "$SCENARIO" "${LONG[@]}" --out "$WORK/dist" --domain "$DOMAIN" --run-id "$RUN" \
      --qos "$QOS" --quiet > "$WORK/launch.log" 2>&1 || fail "the launch failed: $(tail -n 5 "$WORK/launch.log")"
    code=0; wait "$impostor" || code=$?
    pids=()
    [ "$code" -eq 2 ] || fail "the impostor exited $code, not 2: $(tail -n 1 "$WORK/impostor.log")"
    # (as it heard the plant: ready, then a start without it; or only the start)
    grep -q "started \(the run \)\?without this \(one\|process\)" "$WORK/impostor.log" \
      || fail "the impostor was not told why: $(tail -n 1 "$WORK/impostor.log")"
    same "$WORK/inproc20" "$WORK/dist" ;;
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
  keyboard)
    # A person at the keyboard (--input keyboard) on a pseudo-terminal (script(1)), the only
    # driver: 'a' held for a while turns left (delta > 0 in the recording), 'q' quits, and the
    # plant names the vanished driver.
    # Without a pseudo-terminal (no /dev/pts, as in some containers) there is nothing to test:
    # skip, saying why (exit 77 = the test's SKIP_RETURN_CODE).
    command -v script > /dev/null || { echo "SKIP: script(1) is not installed"; exit 77; }
    if ! probe=$(script -qec true /dev/null < /dev/null 2>&1); then
      echo "SKIP: no pseudo-terminal can be made here ($(echo "$probe" | head -n 1))," \
           "and the keyboard driver needs one"
      exit 77
    fi
    LONG=(--set duration_s=60)
    node plant "${LONG[@]}"; node road "${LONG[@]}"; node monitor "${LONG[@]}" --out "$WORK/dist"
    ( sleep 2; for i in $(seq 1 40); do printf 'a'; sleep 0.02; done; sleep 1; printf 'q'; sleep 5 ) |
      script -qefc "$BIN driver $SCENARIO ${LONG[*]} --domain $DOMAIN --run-id $RUN --qos $QOS --input keyboard --engaged" \
        /dev/null > "$WORK/human.log" 2>&1 &
    pids+=($!)
    if wait "${pids[3]}"; then fail "the keyboard driver exited 0 after q"; fi
    grep -q "the person at the keyboard quit (q)" "$WORK/human.log" || fail "no quit: $(tail -n 3 "$WORK/human.log")"
    if wait "${pids[0]}"; then fail "the plant ran on without its driver"; fi
    grep -q "the driver process vanished" "$WORK/plant.log" || fail "the plant did not name the driver"
    wait "${pids[1]}" || true; wait "${pids[2]}" || true
    pids=()
    python3 - "$WORK/dist/inputs.csv" <<'PY' || fail "the keys did not steer"
import csv, sys
d = [float(r["delta"]) for r in csv.DictReader(open(sys.argv[1]))]
assert d[0] == 0.0 and max(d) > 0.001, (d[0], max(d))  # straight at first, then left
print(f"{len(d)} steps recorded, delta up to {max(d):.4f} rad by keyboard")
PY
    ;;
  clock_mismatch)
    # A road started without --clock realtime in a real-time run: refused by the plant at the
    # barrier, named (DDS alone would match nothing between the two liveliness leases, silently).
    node plant --clock realtime --barrier-timeout-s 20
    node road
    node driver --clock realtime; node monitor --clock realtime --out "$WORK/dist"
    if wait "${pids[0]}"; then fail "the plant accepted a road of another clock"; fi
    grep -q "the road runs with --clock lockstep, this process with --clock realtime" \
      "$WORK/plant.log" || fail "the plant's message does not name the road's clock: $(tail -n 2 "$WORK/plant.log")"
    for p in "${pids[@]:1}"; do wait "$p" && fail "a peer exited 0 after the refusal"; done || true
    pids=() ;;
  kill_driver)
    # The driver killed mid-run: the plant names it within 1 s, every process exits, and the trace
    # written so far is a valid prefix of the in-process one.
    udp_only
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
    # The goal is 1 s: the driver's participant lease (0.6 s) confirms it (runtime/node_common.h);
    # the bound is generous for a busy machine.
    awk -v e="$noticed" 'BEGIN { exit !(e < 1.5) }' || fail "the plant took $noticed s to notice"
    awk -v e="$elapsed" 'BEGIN { exit !(e < 3.0) }' || fail "the plant took $elapsed s to exit"
    for p in "${pids[1]}" "${pids[3]}"; do wait "$p" && true; done
    pids=()
    rows=$(wc -l < "$WORK/dist/trace.csv")
    head -n "$rows" "$WORK/inproc/trace.csv" | cmp - "$WORK/dist/trace.csv" \
      || fail "the partial trace is not a prefix of the full one"
    awk -F, 'NF != 46 { exit 1 }' "$WORK/dist/trace.csv" || fail "a row of the partial trace is broken"
    # The killed process leaves its shared-memory segments behind (docs/fast-dds.md): remove the ones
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
# The monitor reads the state topic only (the plant accounts for the inputs).
assert sorted(r["topics"]) == ["state"], r["topics"]
st = r["topics"]["state"]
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
    # in-process ones (rows flushed as written). Over UDP, as the other lockstep kill tests: over
    # shared memory a monitor killed holding its port's lock stalls the plant's sends for 1 s
    # each, the road and the driver take the plant for dead, and a process may even crash
    # (docs/protocol.md, "Faults (lockstep)").
    udp_only
    node monitor --out "$WORK/dist"; node plant; node road; node driver
    for i in $(seq 1 200); do
      [ -f "$WORK/dist/trace.csv" ] && [ "$(wc -l < "$WORK/dist/trace.csv")" -gt 100 ] && break
      sleep 0.05
    done
    kill -9 "${pids[0]}"
    wait "${pids[0]}" 2>/dev/null || true
    # The run's required monitor is gone: the run fails, named, and no process exits 0 (the
    # plant notices when the monitor's reader is unmatched, at its participant's lease).
    if wait "${pids[1]}"; then fail "the plant exited 0 without its monitor"; fi
    grep -q "a reader of the state topic vanished by step [0-9]*\|cannot publish the state" "$WORK/plant.log" \
      || fail "the plant did not name the lost monitor: $(tail -n 3 "$WORK/plant.log")"
    for i in 2 3; do
      if wait "${pids[$i]}"; then fail "a producer exited 0 without the run's monitor"; fi
    done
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
    wait "${pids[2]}" || fail "the monitor failed"
    pids=()
    # inputs.csv has what the plant integrated: step 2500 the held sample of 2499, not the NaN.
    awk -F, '$1 == 2499 { u = $3 } $1 == 2500 { found = ($3 == u && $3 != "nan") } END { exit !found }' \
      "$WORK/dist/inputs.csv" || fail "inputs.csv does not show the held sample at step 2500"
    grep -q "road: step 2500: u_m\[0\] = nan is not a finite number; refused, not integrated" \
      "$WORK/plant.log" || fail "the plant's log does not name the topic, step and field: $(cat "$WORK/plant.log")"
    python3 - "$WORK/dist/summary.json" <<'PY' || fail "the plant's account of the NaN"
import json, sys
p = json.load(open(sys.argv[1]))["plant"]
road = p["inputs"]["road"]
assert road["refused"] == {"nan": 1, "inf": 0, "range": 0, "past": 0, "future": 0, "run_id": 0,
                          "foreign": 0}, road
assert road["held"] == 1 and road["max_hold_steps"] == 1 and road["late"] == 0, road
assert p["hold_starts"] == 1 and p["events"] == [], p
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
  one_folder)
    # A second run into the --out of a launch under way (another launch, a roadrig run, a monitor
    # started by hand) is refused at once, exit 2, naming the launch that holds the folder; the
    # launch's files stay its own run's, byte for byte roadrig run's.
    LONG=(--set duration_s=60)
    "$BIN" run "$SCENARIO" "${LONG[@]}" --out "$WORK/inproc" --quiet > /dev/null
    "$BIN" launch "$SCENARIO" "${LONG[@]}" --out "$WORK/dist" --domain "$DOMAIN" --run-id "$RUN" \
      --quiet > "$WORK/launch.log" 2>&1 &
    pids+=($!)
    for i in $(seq 1 200); do
      [ -f "$WORK/dist/trace.csv" ] && [ "$(wc -l < "$WORK/dist/trace.csv")" -gt 10 ] && break
      sleep 0.05
    done
    OTHER="$SRC/scenarios/paper/pit.yaml"
    for second in "launch $OTHER --domain $DOMAIN --run-id ${RUN}b" "run $OTHER" \
                  "monitor $OTHER --domain $DOMAIN --run-id ${RUN}b --qos $QOS"; do
      code=0
      # shellcheck disable=SC2086
      "$BIN" $second --out "$WORK/dist" --quiet > "$WORK/second.log" 2>&1 || code=$?
      [ "$code" = 2 ] || fail "a second run ($second) into a held folder exited $code: $(cat "$WORK/second.log")"
      grep -q "dist: is in use by another run: pid ${pids[0]}, roadrig launch" "$WORK/second.log" \
        || fail "the refusal does not name the launch: $(cat "$WORK/second.log")"
    done
    kill -0 "${pids[0]}" 2>/dev/null || fail "the launch ended before the second runs were tried"
    wait "${pids[0]}" || fail "the launch failed: $(cat "$WORK/launch.log")"
    pids=()
    same "$WORK/inproc" "$WORK/dist" ;;
  run_interrupt)
    # `roadrig run` into the folder of an earlier run, stopped by SIGINT and by SIGTERM mid-run:
    # exit 1, whole rows that are a prefix of the full trace, a failure.json that says it was
    # stopped, and no summary.json of the earlier run beside the new trace.
    LONG=(--set duration_s=20000)
    "$BIN" run "$SCENARIO" --out "$WORK/full" --quiet > /dev/null
    for sig in INT TERM; do
      "$BIN" run "$SCENARIO" --out "$WORK/again" --quiet > /dev/null  # the earlier run
      [ -f "$WORK/again/summary.json" ] || fail "the earlier run wrote no summary"
      "$BIN" run "$SCENARIO" "${LONG[@]}" --out "$WORK/again" --quiet > "$WORK/run.log" 2>&1 &
      pids+=($!)
      wait_rows "$WORK/again/trace.csv" 2000 60 || fail "the rerun did not start"
      kill -"$sig" "${pids[0]}"
      code=0
      wait "${pids[0]}" || code=$?
      pids=()
      [ "$code" = 1 ] || fail "roadrig run stopped by SIG$sig exited $code, not 1: $(cat "$WORK/run.log")"
      grep -q "failed: stopped; the trace up to here is in" "$WORK/run.log" \
        || fail "the stop was not said: $(cat "$WORK/run.log")"
      [ -f "$WORK/again/summary.json" ] && fail "the earlier run's summary.json is still there"
      python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["error"] == "stopped"' \
        "$WORK/again/failure.json" || fail "failure.json does not say stopped"
      rows=$(wc -l < "$WORK/again/trace.csv")
      [ "$rows" -le "$(wc -l < "$WORK/full/trace.csv")" ] || rows=$(wc -l < "$WORK/full/trace.csv")
      head -n "$rows" "$WORK/full/trace.csv" | cmp - <(head -n "$rows" "$WORK/again/trace.csv") \
        || fail "the stopped trace is not a prefix of the full one"
      [ "$(tail -c 1 "$WORK/again/trace.csv" | od -An -c | tr -d ' ')" = '\n' ] \
        || fail "the stopped trace ends in a torn row"
    done ;;
  monitor_restart|monitor_kill_restart)
    # The monitor stopped (SIGTERM; or SIGKILLed) mid-run and started again: the new one records
    # from where it joined, as a late joiner does, and the run goes on without it in between (60 s
    # simulated: about 7 s here, time enough for the second monitor to join).
    LATE=(--set monitor=optional --set duration_s=60)
    [ "$MODE" = monitor_kill_restart ] && udp_only
    "$BIN" run "$SCENARIO" "${LATE[@]}" --out "$WORK/inproc" --quiet > /dev/null
    node monitor "${LATE[@]}" --out "$WORK/dist"
    node plant "${LATE[@]}"; node road "${LATE[@]}"; node driver "${LATE[@]}"
    sleep 1.5
    if [ "$MODE" = monitor_restart ]; then
      kill -TERM "${pids[0]}"
      if wait "${pids[0]}"; then fail "a stopped monitor exited 0"; fi
      grep -q "failed: stopped" "$WORK/monitor.log" || fail "the stopped monitor did not say so"
    else
      kill -KILL "${pids[0]}"
      wait "${pids[0]}" || true
    fi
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
      || fail "replay named the wrong cell: $(cat "$WORK/replay_tampered.log")"
    # What replay certifies is the files as they are: a swapped header, an altered t (which the
    # plant never reads) and a forged SHA-256 are each refused, named.
    cp "$WORK/dist/trace.csv" "$WORK/tampered/trace.csv"
    sed -i '1s/phi,theta/theta,phi/' "$WORK/tampered/trace.csv"
    "$BIN" replay "$WORK/tampered" > "$WORK/replay_tampered.log" 2>&1 && fail "replay accepted a swapped header"
    grep -q "trace.csv:1: the header is not trace.csv's" "$WORK/replay_tampered.log" \
      || fail "replay did not name the header: $(cat "$WORK/replay_tampered.log")"
    cp "$WORK/dist/trace.csv" "$WORK/tampered/trace.csv"
    awk -F, -v OFS=, 'NR == 11 { $2 = $2 + 0.5 } { print }' "$WORK/dist/inputs.csv" > "$WORK/tampered/inputs.csv"
    "$BIN" replay "$WORK/tampered" > "$WORK/replay_tampered.log" 2>&1 && fail "replay accepted an altered t"
    grep -q "inputs.csv:11: t: recorded .*, but step 9 is at t = " "$WORK/replay_tampered.log" \
      || fail "replay did not name the t: $(cat "$WORK/replay_tampered.log")"
    cp "$WORK/dist/inputs.csv" "$WORK/tampered/inputs.csv"
    sed -i 's/"trace_csv_sha256": "[0-9a-f]\{8\}/"trace_csv_sha256": "00000000/' "$WORK/tampered/summary.json"
    "$BIN" replay "$WORK/tampered" > "$WORK/replay_tampered.log" 2>&1 && fail "replay accepted a forged SHA-256"
    grep -q "differs at trace.csv as a whole: its SHA-256 is" "$WORK/replay_tampered.log" \
      || fail "replay did not name the SHA-256: $(cat "$WORK/replay_tampered.log")"
    "$BIN" replay "$WORK/dist" > /dev/null 2>&1 || fail "the honest recording no longer replays" ;;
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
    cmp -s "$WORK/inproc/trace.csv" "$WORK/dist/trace.csv" && fail "the plant ignored the topic"
    # The record says the road came from outside the scenario, and from whom.
    python3 - "$WORK/dist/summary.json" <<'PY' || fail "the record of the road: $(grep -A3 '"road":' "$WORK/dist/summary.json" | head -8)"
import json, sys
rec = json.load(open(sys.argv[1]))["recording"]
assert rec["road_source"] == "external" and rec["steering_source"] == "scenario", rec
assert [r["name"] for r in rec["road"]] == ["foreign_road"], rec["road"]
PY
    ;;
  rt_same)
    # Real time (--clock realtime): with nothing late, the same trace.csv, inputs.csv and summary
    # (but for the recording and the plant's account) as `roadrig run`, byte for byte. Open-loop
    # producers run ahead and are never late; a closed-loop driver must answer each state within
    # the step, which a loaded 2-core machine does not always do: then the trace must equal the
    # in-process one up to the first step held, and the held steps are the late ones.
    "$BIN" launch "$SCENARIO" --out "$WORK/dist" --domain "$DOMAIN" --run-id "$RUN" --quiet \
      --clock realtime > "$WORK/launch.log" &
    pids+=($!)
    # No process of a real-time run maps Fast DDS's shared memory (roadrig_realtime_participant:
    # a SIGKILLed peer could leave its port locked and stall the others for seconds).
    sleep 2
    looked=0
    for p in $(pgrep -f -- "--run-id $RUN( |$)"); do
      if grep -q "/dev/shm/fastrtps" "/proc/$p/maps" 2>/dev/null; then
        fail "a real-time process maps shared memory: $(tr '\0' ' ' < "/proc/$p/cmdline")"
      fi
      looked=$((looked + 1))
    done
    [ "$looked" -ge 5 ] || fail "only $looked processes of the run (launch and four) to look at"
    wait "${pids[0]}" || fail "launch --clock realtime failed"
    pids=()
    grep -q "in real time" "$WORK/dist/logs/plant.log" || fail "the plant did not run in real time"
    # Real time's default scheduling (docs/realtime.md): SCHED_FIFO 80 and locked memory for the
    # plant and a closed-loop driver where permitted (root here, as in CI), else a warning.
    sched_roles=(plant); grep -q "closed_loop" "$SCENARIO" && sched_roles+=(driver)
    for role in "${sched_roles[@]}"; do
      log="$WORK/dist/logs/$role.log"
      if [ "$(id -u)" = 0 ]; then
        grep -q "real time: SCHED_FIFO 80, memory locked" "$log" \
          || fail "the $role (root) is not at SCHED_FIFO 80 with locked memory: $(grep 'real time' "$log")"
      else
        grep -q "real time: SCHED_FIFO 80\|SCHED_FIFO 80 (the default) not permitted" "$log" \
          || fail "the $role neither runs at SCHED_FIFO 80 nor says why not"
      fi
    done
    plant_account 'assert p["clock"] == "realtime" and p["steps"] > 0 and p["lateness_us"]["p50"] > 0, p'
    late=$(python3 -c "import json; p = json.load(open('$WORK/dist/summary.json'))['plant']; print(p['inputs']['driver']['late'] + p['inputs']['road']['late'])")
    if [ "$late" -eq 0 ]; then
      same "$WORK/inproc" "$WORK/dist" realtime
    else
      echo "$late late samples (held): comparing up to the first"
      python3 - "$WORK" <<'PY' || fail "the real-time trace differs before its first held step"
import json, sys
w = sys.argv[1]
p = json.load(open(f"{w}/dist/summary.json"))["plant"]
i = p["inputs"]["driver"]
assert json.load(open(f"{w}/dist/summary.json"))["inputs"] == "closed_loop", "open-loop producers were late"
# On a busy machine the road (not on the plant's critical path, normal scheduler) may be late
# too: the trace is the in-process one up to the first step held for either input.
r = p["inputs"]["road"]
late = [t for t in (i, r) if t["late"] > 0]
assert all(t["late"] == t["held"] and sum(t["refused"].values()) == 0 for t in (i, r)), p["inputs"]
first = min(t["first_held_step"] for t in late)
a = open(f"{w}/inproc/trace.csv").read().splitlines()
b = open(f"{w}/dist/trace.csv").read().splitlines()
rows = 1 + (first + 9) // 10  # header + the rows of steps 0, 10, ... below first
assert len(b) == len(a) and a[:rows] == b[:rows], f"differs before step {first}"
print(f"identical up to step {first}, the first of {i['held'] + r['held']} held steps")
PY
    fi ;;
  rt_kill_road|rt_kill_driver)
    # Real time, a producer SIGKILLed mid-run: noticed within 250 ms of the kill (its liveliness
    # lease), its steps held by the policy, the events in the summary; restarted with --rejoin it
    # takes up and the run goes on to its end. The monitor records the gap of the dead topic.
    ROLE=${MODE#rt_kill_}
    RT=(--clock realtime --set duration_s=15 --set input_policy.max_held_steps=10000)
    node monitor "${RT[@]}" --out "$WORK/dist"; node plant "${RT[@]}"; node road "${RT[@]}"; node driver "${RT[@]}"
    victim=$([ "$ROLE" = road ] && echo 2 || echo 3)
    wait_rows "$WORK/dist/trace.csv" 300 || fail "the run did not get going"
    kill -9 "${pids[$victim]}"
    killed_ns=$(date +%s%N)
    wait_line "$WORK/plant.log" "the $ROLE vanished" 5 || fail "the plant did not notice the dead $ROLE"
    seen_ns=$(sed -n "s/.*the $ROLE vanished.*(wall \([0-9]*\) ns)/\1/p" "$WORK/plant.log" | head -n 1)
    ms=$(( (seen_ns - killed_ns) / 1000000 ))
    echo "the plant noticed the dead $ROLE $ms ms after the kill"
    [ "$ms" -lt 250 ] || fail "the dead $ROLE was noticed after $ms ms (lease 100 ms + 50 ms grace; bound 250 ms)"
    sleep 0.5
    mv "$WORK/$ROLE.log" "$WORK/${ROLE}1.log"
    node "$ROLE" "${RT[@]}" --rejoin
    wait "${pids[1]}" || fail "the plant did not finish the run"
    wait "${pids[4]}" || fail "the restarted $ROLE failed"
    other=$([ "$ROLE" = road ] && echo 3 || echo 2)
    wait "${pids[$other]}" || fail "the other producer failed"
    wait "${pids[0]}" || fail "the monitor failed: $(tail -n 2 "$WORK/monitor.log")"
    pids=()
    # The recording has what the plant integrated, held steps included: replayed in one
    # process, the run with its holds gives the same bits.
    "$BIN" replay "$WORK/dist" > "$WORK/replay.log" 2>&1 || fail "replay: $(cat "$WORK/replay.log")"
    grep -q identical "$WORK/replay.log" || fail "replay did not say identical"
    grep -q "rejoining at step" "$WORK/$ROLE.log" || fail "the restarted $ROLE did not rejoin"
    plant_account "
role = '$ROLE'; other = 'driver' if role == 'road' else 'road'
assert ('peer_vanished', role) in ev and ('peer_rejoined', role) in ev and p['hold_starts'] >= 1, (ev, p['hold_starts'])
assert ev.index(('peer_vanished', role)) < ev.index(('peer_rejoined', role)), ev
i = p['inputs'][role]
assert i['held'] > 100 and i['late'] > 100 and i['max_hold_steps'] > 100, i
assert p['inputs'][other]['held'] == 0, p['inputs'][other]
t = r['topics']
assert r['complete'] and not r['input_topics_complete'], r
assert t['state']['missing_steps'] == 0 and sorted(t) == ['state'], t
print('held', i['held'], 'steps of the', role, '; events', ev)
"
    [ "$(wc -l < "$WORK/dist/trace.csv")" -eq 1502 ] || fail "the trace is not complete" ;;
  rt_policy_stop)
    # Real time, the road killed and not restarted: after max_held_steps held steps the policy
    # ends the run, named; the peers hear the abort; the trace ends in a whole row.
    RT=(--clock realtime --set duration_s=30 --set input_policy.max_held_steps=100)
    node monitor "${RT[@]}" --out "$WORK/dist"; node plant "${RT[@]}"; node road "${RT[@]}"; node driver "${RT[@]}"
    wait_rows "$WORK/dist/trace.csv" 200 || fail "the run did not get going"
    kill -9 "${pids[2]}"
    if wait "${pids[1]}"; then fail "the plant ran on without its road"; fi
    grep -q "road: 101 steps held in a row (to step [0-9]*), more than max_held_steps 100; the input policy ends the run" \
      "$WORK/plant.log" || fail "the plant's error does not name the policy: $(tail -n 3 "$WORK/plant.log")"
    grep -q "event at step [0-9]*: road: 101 steps held" "$WORK/plant.log" || fail "no policy event"
    for i in 0 3; do wait "${pids[$i]}" && fail "a peer exited 0 after the abort"; done || true
    pids=()
    # The monitor's failure.json: the error and the plant's account, sent before its abort.
    python3 - "$WORK/dist/failure.json" <<'PY' || fail "failure.json: $(cat "$WORK/dist/failure.json")"
import json, sys
f = json.load(open(sys.argv[1]))
assert "aborted" in f["error"] and f["trace_file"] == "trace.csv", f
p = f["plant"]
ev = [(e["kind"], e["peer"]) for e in p["events"]]
assert ev == [("peer_vanished", "road"), ("policy_stop", "")], ev
assert p["inputs"]["road"]["max_hold_steps"] == 101 and p["inputs"]["driver"]["held"] == 0, p["inputs"]
PY
    awk -F, 'NR == 1 { n = NF } NF != n { exit 1 }' "$WORK/dist/trace.csv" || fail "a broken row in the trace" ;;
  plant_killed|rt_plant_killed)
    # The plant SIGKILLed mid-run (lockstep; or real time): road, driver and monitor notice it,
    # say so and exit 1 within a few seconds; trace.csv and inputs.csv stay whole-row prefixes
    # of the full run's.
    LONG=(--set duration_s=600)
    if [ "$MODE" = rt_plant_killed ]; then LONG+=(--clock realtime); else udp_only; fi
    "$BIN" run "$SCENARIO" --set duration_s=600 --out "$WORK/inproc" --quiet > /dev/null
    node monitor "${LONG[@]}" --out "$WORK/dist"; node plant "${LONG[@]}"; node road "${LONG[@]}"; node driver "${LONG[@]}"
    wait_rows "$WORK/dist/trace.csv" 300 || fail "the run did not get going"
    kill -9 "${pids[1]}"
    start=$(date +%s.%N)
    for i in 0 2 3; do
      if wait "${pids[$i]}"; then fail "a peer of a dead plant exited 0"; fi
    done
    elapsed=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.2f", b - a }')
    pids=()
    echo "road, driver and monitor exited $elapsed s after the plant's death"
    awk -v e="$elapsed" 'BEGIN { exit !(e < 4.0) }' || fail "the peers took $elapsed s to exit"
    for role in road driver monitor; do
      grep -q "the plant vanished" "$WORK/$role.log" || fail "the $role did not name the plant: $(tail -n 2 "$WORK/$role.log")"
    done
    for f in trace inputs; do
      rows=$(wc -l < "$WORK/dist/$f.csv")
      head -n "$rows" "$WORK/inproc/$f.csv" | cmp - "$WORK/dist/$f.csv" || fail "$f.csv is not a prefix of the full one"
    done ;;
  rt_monitor_restart)
    # Real time, the monitor SIGKILLed mid-run and started again: the plant does not wait for
    # it (its writers never block), the new monitor writes part files from where it joined and
    # records the steps before as a gap; the run itself is untouched.
    RT=(--clock realtime --set monitor=optional --set duration_s=12)
    "$BIN" run "$SCENARIO" --set monitor=optional --set duration_s=12 --out "$WORK/inproc" --quiet > /dev/null
    node monitor "${RT[@]}" --out "$WORK/dist"; node plant "${RT[@]}"; node road "${RT[@]}"; node driver "${RT[@]}"
    wait_rows "$WORK/dist/trace.csv" 200 || fail "the run did not get going"
    kill -9 "${pids[0]}"
    wait "${pids[0]}" || true
    sleep 1
    mv "$WORK/monitor.log" "$WORK/monitor1.log"
    node monitor "${RT[@]}" --out "$WORK/dist"
    for p in "${pids[@]:1:3}"; do wait "$p" || fail "a process of the run failed"; done
    if wait "${pids[4]}"; then fail "the restarted monitor called its recording complete"; fi
    pids=()
    check_part_files
    plant_account 'assert all(i["held"] == 0 for i in p["inputs"].values()), p["inputs"]' ;;
  bad_samples|rt_bad_samples)
    # A road that sends one bad sample of every kind (foreign_road.cc "mix"): none integrated,
    # each counted by kind and named in the plant's log, the run completes with the policy's
    # holds for the three steps whose sample was refused. Lockstep, or the plant in real time.
    # The second writer's samples (the past, the far future, another run) come from a process
    # the plant did not admit: refused as foreign, whatever they say.
    # In real time the plant keeps the normal scheduler here (--normal-scheduler), and says so.
    CLK=(); [ "$MODE" = rt_bad_samples ] && CLK=(--clock realtime)
    PLANT_SCHED=(); [ "$MODE" = rt_bad_samples ] && PLANT_SCHED=(--normal-scheduler)
    node plant "${CLK[@]}" "${PLANT_SCHED[@]}"; node driver "${CLK[@]}"; node monitor "${CLK[@]}" --out "$WORK/dist"
    "$FOREIGN" "$SCENARIO" 'road={type: smooth}' "$DOMAIN" "$RUN" "$QOS" mix "${CLK[@]}" > "$WORK/road.log" 2>&1 &
    pids+=($!)
    wait "${pids[0]}" || fail "the plant failed on refused samples"
    wait "${pids[1]}" || fail "the driver failed"
    wait "${pids[3]}" || fail "the road failed"
    wait "${pids[2]}" || fail "the monitor failed"  # the garbage is a problem of the road topic
    pids=()
    for what in "road: step 2500: u_m\[0\] = nan is not a finite number" \
                "road: step 3000: u_m\[1\] = 5 beyond the limit 1" \
                "road: step 3500: ud_m_per_s\[2\] = inf is not a finite number" \
                "road: step [0-9]* from a writer this run did not admit (participant [0-9a-f]*: not the road"; do
      grep -q "$what" "$WORK/plant.log" || fail "the plant's log does not say '$what'"
    done
    if [ "$MODE" = rt_bad_samples ]; then
      grep -q "real time: the normal scheduler, memory pageable" "$WORK/plant.log" \
        || fail "the plant with --normal-scheduler did not say it kept the normal scheduler"
    fi
    plant_account '
road = p["inputs"]["road"]
assert road["refused"] == {"nan": 1, "inf": 1, "range": 1, "past": 0, "future": 0, "run_id": 0,
                          "foreign": 3}, road
assert road["held"] == 3 and road["max_hold_steps"] == 1 and road["late"] == 0, road
assert p["hold_starts"] == 3 and p["events"] == [], p
assert r["complete"] and not r["input_topics_complete"], r
' ;;
  takeover)
    # Two drivers: the scripted one (strength 10, answering the states) and a person (strength
    # 20) replayed from a recording of a wheel: engage at 1 s, the wheel at a quarter turn left,
    # hand back at 2 s. Exclusive ownership: the person steers in between, the scripted driver
    # before and after, and the monitor records both switches.
    python3 - "$WORK/wheel.events" <<'PY'
import struct, sys
EV_SYN, EV_KEY, EV_ABS, ABS_X, BTN_SOUTH = 0, 1, 3, 0, 0x130
def ev(t, typ, code, value):
    return struct.pack("llHHi", int(t), int(round((t - int(t)) * 1e6)), typ, code, value)
out = [ev(100.0, EV_ABS, ABS_X, 0), ev(100.0, EV_SYN, 0, 0),
       ev(101.0, EV_KEY, BTN_SOUTH, 1), ev(101.0, EV_KEY, BTN_SOUTH, 0),
       ev(101.0, EV_ABS, ABS_X, -16384), ev(101.0, EV_SYN, 0, 0),
       ev(102.0, EV_KEY, BTN_SOUTH, 1), ev(102.0, EV_KEY, BTN_SOUTH, 0)]
open(sys.argv[1], "wb").write(b"".join(out))
PY
    node plant; node road; node monitor --out "$WORK/dist"
    node driver --answer-states
    "$BIN" driver "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN" --qos "$QOS" \
      --input "events:$WORK/wheel.events" --wheel-range-deg 450 > "$WORK/human.log" 2>&1 &
    pids+=($!)
    for p in "${pids[@]}"; do wait "$p" || fail "a process failed"; done
    pids=()
    grep -q "taking over at step 1000 (strength 20)" "$WORK/human.log" || fail "no take-over: $(cat "$WORK/human.log")"
    grep -q "handing back at step 2000" "$WORK/human.log" || fail "no hand-back"
    python3 - "$WORK" "$SRC" <<'PY' || fail "the switch of drivers: $(grep driver_owners "$WORK/dist/summary.json" | head -c 600)"
import csv, json, math, sys
work = sys.argv[1]
rec = json.load(open(f"{work}/dist/summary.json"))["recording"]
owners = [(o["from_step"], o["strength"]) for o in rec["driver_owners"]]
# The scripted driver from step 0, the person from about 1000, the scripted driver again from
# about 2000. Right at a switch the plant may integrate a sample of each writer in turn while
# the new one's first samples arrive: a switch is a stretch of at most 100 steps, and nothing
# changes owner outside the two stretches.
assert owners[0] == (0, 10) and owners[-1][1] == 10 and 2000 <= owners[-1][0] < 2100, owners
assert any(s == 20 and 1000 <= k < 1100 for k, s in owners), owners
assert all(1000 <= k < 1100 or 2000 <= k < 2100 for k, _ in owners[1:]), owners
assert json.load(open(f"{work}/dist/summary.json"))["plant"]["inputs"]["driver"]["held"] == 0
# Who: the person's stretches come from outside the scenario, the scripted driver's from it.
for o in rec["driver_owners"]:
    assert o["driver"]["source"] == ("external" if o["strength"] == 20 else "scenario"), o
assert rec["steering_source"] == "mixed", rec["steering_source"]
dist = {int(r["step"]): r for r in csv.DictReader(open(f"{work}/dist/inputs.csv"))}
inproc = {int(r["step"]): r for r in csv.DictReader(open(f"{work}/inproc/inputs.csv"))}
ratio = float(json.load(open(f"{work}/dist/summary.json"))["scenario"]["vehicle"]["steering_ratio"])
person = 0.5 * 450.0 * math.pi / 180.0 / ratio   # half the axis to the left, 450 deg wheel range
# The record is what the plant integrated: the person's stretches are exactly the steps whose
# command is the person's (the scripted driver's step steer never takes that value).
shown = []
for k in sorted(dist):
    s = 20 if float(dist[k]["delta"]) == person and float(inproc[k]["delta"]) != person else 10
    if not shown or shown[-1][1] != s:
        shown.append((k, s))
assert owners == shown, (owners, shown)
for k in range(1200, 2000):
    assert float(dist[k]["delta"]) == person, (k, dist[k]["delta"], person)
# What the plant integrated (its trace, a row every 10 steps) agrees with the recording.
trace = {round(float(r["t"]) * 1000): r for r in csv.DictReader(open(f"{work}/dist/trace.csv"))}
for k in range(1200, 2000, 10):
    assert float(trace[k]["delta"]) == person, (k, trace[k]["delta"])
for k in list(range(0, 1000, 10)) + list(range(2200, max(trace) + 1, 10)):
    assert float(trace[k]["delta"]) == float(inproc[k]["delta"]), (k, trace[k]["delta"])
for k in list(range(0, 1000)) + list(range(2200, max(dist) + 1)):
    assert dist[k]["delta"] == inproc[k]["delta"], (k, dist[k]["delta"], inproc[k]["delta"])
print("owners", owners, "; the person's delta", person)
PY
    ;;
  peers)
    # Unicast discovery as across machines, here to loopback: the lab profile (no multicast) and
    # then --peers 127.0.0.1 on launch (passed on to every role). Both equal `roadrig run` byte
    # for byte, whatever participant ids the pids give: the lab profile reaches every id a
    # process may take (one that reached ids 0-3 only would leave a run of four discovering
    # nothing).
    LAB=(--qos "$SRC/deploy/qos/lab.xml" --domain "$DOMAIN" --quiet --barrier-timeout-s 60)
    "$BIN" run "$SCENARIO" --out "$WORK/inproc" --quiet > /dev/null
    "$BIN" launch "$SCENARIO" "${LAB[@]}" --run-id "${RUN}a" --out "$WORK/lab" > "$WORK/lab.log" 2>&1 \
      || fail "launch with the lab profile: $(cat "$WORK/lab.log")"
    "$BIN" launch "$SCENARIO" "${LAB[@]}" --run-id "${RUN}b" --peers 127.0.0.1 --out "$WORK/peers" \
      > "$WORK/peers.log" 2>&1 || fail "launch --peers: $(cat "$WORK/peers.log")"
    for d in lab peers; do
      for f in trace.csv inputs.csv; do
        cmp "$WORK/$d/$f" "$WORK/inproc/$f" || fail "$d: $f differs from roadrig run"
      done
    done
    for role in plant road driver monitor; do
      head -n 1 "$WORK/peers/logs/$role.log" | grep -q "peers 127.0.0.1 (participant ids 0-59)" \
        || fail "the $role's first line does not name its peers: $(head -n 1 "$WORK/peers/logs/$role.log")"
    done
    "$BIN" plant "$SCENARIO" --domain "$DOMAIN" --run-id x --peers 10.0.0.300 > "$WORK/bad.log" 2>&1 \
      && fail "a mistyped peer was accepted"
    [ "$("$BIN" plant "$SCENARIO" --peers 10.0.0.300 > /dev/null 2>&1; echo $?)" = 2 ] \
      || fail "a mistyped peer is not bad usage (exit 2)"
    grep -q "'10.0.0.300' is not an IPv4 address" "$WORK/bad.log" || fail "the bad peer is not named: $(cat "$WORK/bad.log")" ;;
  *) fail "unknown mode $MODE" ;;
esac
echo "PASS $MODE $(basename "$SCENARIO")"
