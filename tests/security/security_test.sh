#!/usr/bin/env bash
# DDS Security with real processes (docs/security.md), compared with `roadrig run`.
# usage: security_test.sh BIN SOURCE_DIR WORK DOMAIN MODE SCENARIO INTRUDER [CYCLONE_READER]
# Every process this script starts is stopped by it (trap); each test has its own domain id and
# run ids, so that tests can run in parallel. Exit 77: skipped (the reason printed).
set -euo pipefail
BIN=$1 SRC=$2 WORK=$3 DOMAIN=$4 MODE=$5 SCENARIO=$6 INTRUDER=$7 CYCLONE=${8:-}
export SKIP_DEFAULT_XML=1
rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK"
pids=()
cleanup() { for p in "${pids[@]:-}"; do [ -n "$p" ] && kill -9 "$p" 2>/dev/null || true; done; }
trap cleanup EXIT
RUN="s$$"
QOS="$SRC/deploy/qos/local.xml"
LAB="$WORK/lab"
fail() {
  echo "FAIL: $*" >&2
  for f in "$WORK"/*/logs/*.log "$WORK"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 5 "$f"; }; done
  exit 1
}
same() {  # same INPROC DIST: trace.csv, inputs.csv and summary.json (but for the monitor's
          # "recording", which must be complete, and the plant's account, which must be clean)
  cmp "$1/trace.csv" "$2/trace.csv" || fail "trace.csv differs ($1 vs $2)"
  cmp "$1/inputs.csv" "$2/inputs.csv" || fail "inputs.csv differs ($1 vs $2)"
  python3 - "$1/summary.json" "$2/summary.json" <<'PY' || fail "summary.json differs ($1 vs $2)"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
rec, p = b.pop("recording", None), b.pop("plant", None)
assert rec is not None and rec["complete"] is True, rec
assert json.dumps(a) == json.dumps(b), "the rest of summary.json differs"
for topic, i in p["inputs"].items():
    assert i["late"] == i["held"] == sum(i["refused"].values()) == 0, (topic, i)
PY
}
refused() {  # refused WHAT REGEX CMD...: CMD exits 2 at once, its error matching REGEX
  local what=$1 regex=$2; shift 2
  local code=0 start=$SECONDS
  "$@" > "$WORK/refused.log" 2>&1 || code=$?
  [ "$code" -eq 2 ] || fail "$what: exit $code, not 2: $(tail -n 2 "$WORK/refused.log")"
  grep -q -- "$regex" "$WORK/refused.log" || fail "$what: not said ($regex): $(tail -n 2 "$WORK/refused.log")"
  [ $((SECONDS - start)) -lt 10 ] || fail "$what: took $((SECONDS - start)) s, not refused at once"
}
node() {  # node ROLE [ARGS...] &: one process in the background, its log in WORK
  local role=$1; shift
  "$BIN" "$role" "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN" --qos "$QOS" "$@" \
      > "$WORK/$role.log" 2>&1 &
  pids+=($!)
}

"$BIN" security init "$LAB" > "$WORK/init.log" || fail "security init failed"
"$BIN" run "$SCENARIO" --out "$WORK/inproc" --quiet > /dev/null

case "$MODE" in
  init_checks)
    # The folder: keys 0600, a certificate per identity of the authority's, documents signed.
    for id in plant road driver monitor doctor; do
      [ "$(stat -c %a "$LAB/$id/key.pem")" = 600 ] || fail "$id/key.pem is not 0600"
      openssl verify -CAfile "$LAB/ca.pem" "$LAB/$id/cert.pem" > /dev/null || fail "$id/cert.pem"
      openssl smime -verify -in "$LAB/$id/permissions.p7s" -CAfile "$LAB/ca.pem" -text \
          > /dev/null 2>&1 || fail "$id/permissions.p7s does not verify"
    done
    [ "$(stat -c %a "$LAB/ca.key")" = 600 ] || fail "ca.key is not 0600"
    refused "init on a folder in use" "exists and is not empty" "$BIN" security init "$LAB"
    refused "a bad driver name" "driver name 'Bad Name'" "$BIN" security add-driver "$LAB" "Bad Name"
    refused "a driver named like a role" "name of a role" "$BIN" security add-driver "$LAB" road
    # Every misconfiguration refused before anything runs, naming the file and the reason.
    P=(plant "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN" --qos "$QOS" --barrier-timeout-s 5)
    refused "no such folder" "no such folder" "$BIN" "${P[@]}" --security "$WORK/nowhere"
    refused "an identity of another role" "identity 'road' is a road, not a plant" \
        "$BIN" "${P[@]}" --security "$LAB" --identity road
    cp -r "$LAB" "$WORK/l1"; rm "$WORK/l1/plant/cert.pem"
    refused "a missing certificate" "l1/plant/cert.pem: missing" "$BIN" "${P[@]}" --security "$WORK/l1"
    cp -r "$LAB" "$WORK/l2"; chmod 644 "$WORK/l2/plant/key.pem"
    refused "a key others can read" "readable by others (mode 0644)" "$BIN" "${P[@]}" --security "$WORK/l2"
    "$BIN" security init "$WORK/other" > /dev/null
    cp -r "$LAB" "$WORK/l3"; cp "$WORK/other/plant/cert.pem" "$WORK/l3/plant/cert.pem"
    refused "another authority's certificate" "not issued by this folder's authority" \
        "$BIN" "${P[@]}" --security "$WORK/l3"
    cp -r "$LAB" "$WORK/l4"
    openssl req -new -key "$WORK/l4/plant/key.pem" -subj "/O=roadrig lab/CN=roadrig plant" \
        -out "$WORK/l4/r.csr" 2> /dev/null
    openssl x509 -req -in "$WORK/l4/r.csr" -CA "$WORK/l4/ca.pem" -CAkey "$WORK/l4/ca.key" \
        -CAcreateserial -days 0 -out "$WORK/l4/plant/cert.pem" 2> /dev/null
    sleep 1.1
    refused "an expired certificate" "l4/plant/cert.pem: expired on" "$BIN" "${P[@]}" --security "$WORK/l4"
    cp -r "$LAB" "$WORK/l5"
    sed -i 's|<topic>roadrig/road</topic>|<topic>roadrig/*</topic>|' "$WORK/l5/plant/permissions.p7s"
    refused "tampered permissions" "l5/plant/permissions.p7s: its signature does not verify" \
        "$BIN" "${P[@]}" --security "$WORK/l5"
    cp -r "$LAB" "$WORK/l6"
    sed -i 's|<allow_unauthenticated_participants>false|<allow_unauthenticated_participants>true|' \
        "$WORK/l6/governance.p7s"
    refused "a tampered governance" "l6/governance.p7s: its signature does not verify" \
        "$BIN" "${P[@]}" --security "$WORK/l6"
    refused "launch with a broken folder" "l5/plant/permissions.p7s" \
        "$BIN" launch "$SCENARIO" --domain "$DOMAIN" --out "$WORK/x" --security "$WORK/l5"
    [ -e "$WORK/x/trace.csv" ] && fail "a refused launch ran"
    # Renewal: new certificates of the same authority, and a run with them.
    "$BIN" security renew "$LAB" plant > /dev/null || fail "renew failed"
    openssl verify -CAfile "$LAB/ca.pem" "$LAB/plant/cert.pem" > /dev/null || fail "renewed cert" ;;
  same)
    "$BIN" launch "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN" --out "$WORK/secured" \
        --security "$LAB" --quiet > "$WORK/launch.log" 2>&1 || fail "the secured launch failed"
    grep -q "DDS Security as 'plant' of $LAB" "$WORK/secured/logs/plant.log" || fail "the plant ran without security"
    same "$WORK/inproc" "$WORK/secured" ;;
  fastdds_reader|cyclone_reader)
    if [ "$MODE" = cyclone_reader ]; then
      [ -n "$CYCLONE" ] || { echo "skipped: no Cyclone DDS (deploy/setup --test installs cyclonedds-dev)"; exit 77; }
      # Loopback, and participant indices that cover the ones Fast DDS takes (docs/fast-dds.md).
      export CYCLONEDDS_URI="<CycloneDDS><Domain><General><Interfaces><NetworkInterface name=\"lo\" multicast=\"true\"/></Interfaces></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>120</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers><SPDPInterval>0.2s</SPDPInterval></Discovery></Domain></CycloneDDS>"
      reader() { "$CYCLONE" "$DOMAIN" "$1" "$2"; }
    else
      reader() { "$INTRUDER" read-state "$DOMAIN" "$1" "$QOS" "$2"; }
    fi
    LONG=(--set duration_s=20)
    # The control: the same reader gets the states of a run without security.
    reader "${RUN}o" 12 > "$WORK/open_reader.log" 2>&1 &
    r=$!; pids+=($r)
    sleep 2
    "$BIN" launch "$SCENARIO" "${LONG[@]}" --domain "$DOMAIN" --run-id "${RUN}o" --out "$WORK/open" \
        --quiet > "$WORK/open.log" 2>&1 || fail "the open launch failed"
    wait "$r" || fail "the reader failed: $(cat "$WORK/open_reader.log")"
    n=$(sed -n 's/^states \([0-9]*\)$/\1/p' "$WORK/open_reader.log")
    [ "${n:-0}" -gt 1000 ] || fail "the reader got only ${n:-0} states of a run without security: it does not work"
    # The secured run: not one state.
    reader "$RUN" 14 > "$WORK/secured_reader.log" 2>&1 &
    r=$!; pids+=($r)
    sleep 2
    "$BIN" launch "$SCENARIO" "${LONG[@]}" --domain "$DOMAIN" --run-id "$RUN" --out "$WORK/secured" \
        --security "$LAB" --quiet > "$WORK/secured.log" 2>&1 || fail "the secured launch failed"
    wait "$r" || fail "the reader failed: $(cat "$WORK/secured_reader.log")"
    grep -qx "states 0" "$WORK/secured_reader.log" || fail "an unauthenticated reader got states: $(cat "$WORK/secured_reader.log")"
    echo "unauthenticated $MODE: $n states of the open run, 0 of the secured one" ;;
  intruding_driver)
    # A writer of DriverCommand on the run's partition, strongest there is (1000). Without
    # security it takes the driver topic (exclusive ownership): the run is not the in-process
    # one. With security it changes not one bit.
    LONG=(--set duration_s=20)
    "$BIN" run "$SCENARIO" "${LONG[@]}" --out "$WORK/inproc20" --quiet > /dev/null
    "$INTRUDER" write-driver "$DOMAIN" "${RUN}o" "$QOS" 15 > "$WORK/open_intruder.log" 2>&1 &
    pids+=($!)
    sleep 1
    code=0
    "$BIN" launch "$SCENARIO" "${LONG[@]}" --domain "$DOMAIN" --run-id "${RUN}o" --out "$WORK/open" \
        --quiet --peer-timeout-s 3 > "$WORK/open.log" 2>&1 || code=$?
    if [ "$code" -eq 0 ] && cmp -s "$WORK/inproc20/trace.csv" "$WORK/open/trace.csv"; then
      fail "the intruder changed nothing of a run without security: it does not work"
    fi
    "$INTRUDER" write-driver "$DOMAIN" "$RUN" "$QOS" 15 > "$WORK/intruder.log" 2>&1 &
    pids+=($!)
    sleep 1
    "$BIN" launch "$SCENARIO" "${LONG[@]}" --domain "$DOMAIN" --run-id "$RUN" --out "$WORK/secured" \
        --security "$LAB" --quiet > "$WORK/secured.log" 2>&1 || fail "the secured launch failed"
    same "$WORK/inproc20" "$WORK/secured" ;;
  driver_writes_state)
    # A driver's credentials cannot write the state topic: refused at its creation, named.
    code=0
    "$INTRUDER" write-state "$DOMAIN" "$RUN" "$QOS" "$LAB" driver > "$WORK/w.log" 2>&1 || code=$?
    [ "$code" -eq 3 ] || fail "a driver's identity created a state writer (exit $code): $(cat "$WORK/w.log")"
    grep -q "permissions of identity 'driver'.* do not allow writing roadrig/state" "$WORK/w.log" \
      || fail "the refusal does not name the topic: $(cat "$WORK/w.log")"
    # A plant whose permissions (changed and signed again by the authority) lack the state
    # topic fails at its start, naming the topic.
    cp -r "$LAB" "$WORK/l7"
    sed -i '/<publish>/,/<\/publish>/{/<topic>roadrig\/state<\/topic>/d}' "$WORK/l7/plant/permissions.xml"
    openssl smime -sign -text -in "$WORK/l7/plant/permissions.xml" -out "$WORK/l7/plant/permissions.p7s" \
        -signer "$WORK/l7/ca.pem" -inkey "$WORK/l7/ca.key"
    code=0
    "$BIN" plant "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN" --qos "$QOS" --security "$WORK/l7" \
        > "$WORK/plant.log" 2>&1 || code=$?
    [ "$code" -ne 0 ] || fail "a plant without the right to write its state ran"
    grep -q "do not allow writing roadrig/state" "$WORK/plant.log" \
      || fail "the plant's error does not name the topic: $(tail -n 2 "$WORK/plant.log")" ;;
  refusals)
    # A road with another lab's credentials: Fast DDS refuses it, and the plant's log says so;
    # the plant never hears it (its barrier times out naming the road).
    "$BIN" security init "$WORK/other" > /dev/null
    node plant --security "$LAB" --barrier-timeout-s 8
    plant=${pids[-1]}
    node road --security "$WORK/other" --barrier-timeout-s 8
    code=0; wait "$plant" || code=$?
    [ "$code" -eq 1 ] || fail "the plant exited $code, not 1"
    grep -q "a participant was refused: it failed authentication" "$WORK/plant.log" \
      || fail "the plant did not say it refused a participant: $(tail -n 3 "$WORK/plant.log")"
    grep -q "timed out waiting for road" "$WORK/plant.log" || fail "the plant heard the road" ;;
  paused)
    # A secured process starved of CPU at the barrier for longer than an unsecured lease (0.6 s;
    # here 2 s, SIGSTOP): with that lease its peers would drop it and Fast DDS 2.9 would never
    # authenticate it again (security::kSecuredParticipantLease). The run starts and equals
    # `roadrig run`.
    node plant --security "$LAB"
    node road --security "$LAB"
    road=${pids[-1]}
    node driver --security "$LAB"
    sleep 3
    kill -STOP "$road"; sleep 2; kill -CONT "$road"
    sleep 1
    node monitor --security "$LAB" --out "$WORK/secured" --quiet
    for p in "${pids[@]}"; do wait "$p" || fail "a process failed"; done
    pids=()
    same "$WORK/inproc" "$WORK/secured" ;;
  rejoined)
    # A monitor that discovers its plant but never hears it (here a participant named as the
    # plant, authenticated, mute: what a stalled Fast DDS 2.9 handshake looks like from the
    # monitor's side) joins again with a new participant 8 s later (node::kUnheardPlantRejoin);
    # meanwhile the run's own plant came, and the run equals `roadrig run`.
    "$INTRUDER" mute-plant "$DOMAIN" "$RUN" "$QOS" 60 "$LAB" plant > "$WORK/mute.log" 2>&1 &
    mute=$!; pids+=($mute)
    sleep 1
    node monitor --security "$LAB" --out "$WORK/secured" --quiet
    monitor=${pids[-1]}
    for _ in $(seq 1 300); do
      grep -q "joining again with a new participant (1 of 2)" "$WORK/monitor.log" && break
      kill -0 "$monitor" 2>/dev/null || fail "the monitor ended before it joined again"
      sleep 0.1
    done
    grep -q "joining again with a new participant (1 of 2)" "$WORK/monitor.log" \
      || fail "the monitor did not join again within 30 s"
    grep -q "the plant of run $RUN was discovered 8 s ago but not one of its messages arrived" \
      "$WORK/monitor.log" || fail "the monitor did not say why it joined again"
    # The mute participant gone and the monitor's new one settled before the run's own
    # processes start: a participant that leaves while others authenticate is where Fast DDS
    # 2.9's handshakes can stall, here between the new monitor and the road (a stall between
    # two joiners, which no process mends: docs/security.md, "Known limits").
    kill "$mute"; wait "$mute" || true
    sleep 2
    node plant --security "$LAB"
    node road --security "$LAB"
    node driver --security "$LAB"
    for p in "${pids[@]}"; do [ "$p" = "$mute" ] || wait "$p" || fail "a process failed"; done
    pids=()
    grep -q "(2 of 2)" "$WORK/monitor.log" && fail "the monitor joined again twice"
    same "$WORK/inproc" "$WORK/secured" ;;
  added_driver)
    # roadrig security add-driver: a driver of its own name steers a secured run.
    "$BIN" security add-driver "$LAB" alice > /dev/null || fail "add-driver failed"
    node plant --security "$LAB"
    node road --security "$LAB"
    node driver --security "$LAB" --identity alice
    node monitor --security "$LAB" --out "$WORK/secured" --quiet
    for p in "${pids[@]}"; do wait "$p" || fail "a process failed"; done
    pids=()
    same "$WORK/inproc" "$WORK/secured" ;;
  *) fail "unknown mode $MODE" ;;
esac
echo "PASS $MODE"
