#!/usr/bin/env bash
# A run across three hosts, made of network namespaces that this script creates and removes:
# the plant on host P, road and driver on host R, the monitor on host M, each with its own
# /dev/shm, joined by a bridge in a fourth namespace. Every process finds the others with
# --peers (unicast discovery); no traffic leaves the namespaces.
# usage: lab_test.sh BIN SOURCE_DIR WORK ID MODE SCENARIO
# ID: the test's own number, for its namespaces (rrID*) and subnet (10.231.ID-200.0/24); the
# DDS domain is ID mod 233 (the namespaces keep tests apart whatever their domains).
# Exits 77 (skipped, with the reason) without root or iproute2, or for the loss mode without nft.
set -euo pipefail
BIN=$1 SRC=$2 WORK=$3 ID=$4 MODE=$5 SCENARIO=$6
DOMAIN=$((ID % 233))
export SKIP_DEFAULT_XML=1
skip() { echo "SKIPPED: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "network namespaces need root"
command -v ip > /dev/null || skip "no ip (iproute2)"
command -v unshare > /dev/null && command -v nsenter > /dev/null || skip "no unshare, nsenter (util-linux)"
if [ "$MODE" = loss ]; then command -v nft > /dev/null || skip "no nft (nftables) for the packet loss"; fi
rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK"
ulimit -c unlimited 2> /dev/null || true
RUN="l$$"
NS="rr$ID"                # namespaces rrID{p,r,m,b}: one set per test
NET="10.231.$((ID - 200))"  # the hosts' subnet, inside the namespaces only
declare -A ADDR=([p]="$NET.1" [r]="$NET.2" [m]="$NET.3")
pids=()
cleanup() {
  for p in "${pids[@]:-}"; do [ -n "$p" ] && kill -9 "$p" 2> /dev/null || true; done
  # And whatever still runs inside the hosts (the discovery server that `fastdds discovery`
  # starts as its child outlives a kill of the wrapper): a namespace deleted leaves its
  # processes running.
  for h in p r m b; do
    ip netns pids "$NS$h" 2> /dev/null | xargs -r kill -9 2> /dev/null || true
  done
  for h in p r m b; do ip netns del "$NS$h" 2> /dev/null || true; done
  for h in p r m; do umount "$WORK/mnt_$h" 2> /dev/null || true; done
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$WORK"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 6 "$f"; }; done
  [ -f "$WORK/pids" ] && { echo "--- processes"; cat "$WORK/pids"; }
  exit 1
}

# The hosts: P, R and M, each a veth into the bridge namespace B.
cleanup
ip netns add "${NS}b"
ip -n "${NS}b" link add br0 type bridge
ip -n "${NS}b" link set br0 up
for h in p r m; do
  ip netns add "$NS$h"
  ip -n "${NS}b" link add "v$h" type veth peer name eth0 netns "$NS$h"
  ip -n "${NS}b" link set "v$h" master br0
  ip -n "${NS}b" link set "v$h" up
  ip -n "$NS$h" addr add "${ADDR[$h]}/24" dev eth0
  ip -n "$NS$h" link set eth0 up
  ip -n "$NS$h" link set lo up
  # the host's mount namespace, kept by a bind mount: a /dev/shm of its own, shared by the
  # processes of the host (road and driver on R), as on a machine of its own
  touch "$WORK/mnt_$h"
  unshare --mount="$WORK/mnt_$h" --propagation private mount -t tmpfs tmpfs /dev/shm
done

# on HOST ROLE [ARGS...] &: one process on a host (its network and mount namespaces), its peers
# the two other hosts. The pid is the process's (nsenter and ip exec it).
on() {
  local host=$1 role=$2 peers="" h
  shift 2
  for h in p r m; do [ "$h" = "$host" ] || peers+="${peers:+,}${ADDR[$h]}"; done
  [ -n "${PEERS_OF[$host]:-}" ] && peers=${PEERS_OF[$host]}
  local found=(--peers "$peers")
  [ -n "${DISCOVERY:-}" ] && found=(--discovery-server "$DISCOVERY")
  nsenter --mount="$WORK/mnt_$host" ip netns exec "$NS$host" \
    "$BIN" "$role" "$SCENARIO" --domain "$DOMAIN" --run-id "$RUN" "${found[@]}" "$@" \
    > "$WORK/$role.log" 2>&1 &
  pids+=($!)
  echo "$! $role on ${ADDR[$host]}" >> "$WORK/pids"
}
declare -A PEERS_OF=()
run_all() {  # the four processes; ARGS for each
  on m monitor --out "$WORK/dist" "$@"
  on p plant "$@"
  on r road "$@"
  on r driver "$@"
}
. "$SRC/tests/wait_rows.sh"  # wait_rows FILE N [SECONDS]
same() {  # trace.csv and inputs.csv identical to roadrig run's
  for f in trace.csv inputs.csv; do
    cmp "$WORK/inproc/$f" "$WORK/dist/$f" || fail "$f differs from roadrig run's"
  done
  echo "trace.csv and inputs.csv identical to roadrig run's ($(wc -l < "$WORK/dist/trace.csv") rows)"
}
prefix() {  # the files written are whole-row prefixes of roadrig run's
  for f in trace.csv inputs.csv; do
    local rows
    rows=$(wc -l < "$WORK/dist/$f")
    [ "$rows" -gt 1 ] || fail "$f: nothing recorded"
    head -n "$rows" "$WORK/inproc/$f" | cmp - "$WORK/dist/$f" || fail "$f is not a prefix of roadrig run's"
    echo "$f: $rows of $(wc -l < "$WORK/inproc/$f") rows, a prefix"
  done
}
all_fail() {  # every process of the run exits non-zero
  local i
  for i in 0 1 2 3; do
    if wait "${pids[$i]}"; then fail "$(sed -n "$((i + 1))p" "$WORK/pids") exited 0"; fi
  done
  pids=()
}
first_line() {  # each process's first log line names its peers
  local role
  for role in plant road driver monitor; do
    grep -q "roadrig $role on domain $DOMAIN, run $RUN: transports UDPv4 on every interface.*; peers 10\." \
      "$WORK/$role.log" || fail "the $role's first line does not say its peers: $(head -n 1 "$WORK/$role.log")"
  done
}

"$BIN" run "$SCENARIO" --out "$WORK/inproc" --quiet > /dev/null
case "$MODE" in
  same)
    # Byte for byte the in-process run, across the three hosts.
    run_all
    for i in 0 1 2 3; do wait "${pids[$i]}" || fail "$(sed -n "$((i + 1))p" "$WORK/pids") failed"; done
    pids=()
    first_line
    same ;;
  secured)
    # DDS Security across the three hosts (docs/security.md): byte for byte the in-process run.
    "$BIN" security init "$WORK/security" > /dev/null || fail "security init failed"
    run_all --security "$WORK/security"
    for i in 0 1 2 3; do wait "${pids[$i]}" || fail "$(sed -n "$((i + 1))p" "$WORK/pids") failed"; done
    pids=()
    grep -q "DDS Security as 'plant'" "$WORK/plant.log" || fail "the plant ran without security"
    same ;;
  loss)
    # 10 % of the UDP packets that reach host R dropped (nftables in R's namespace): reliable
    # topics resend, and the run is still byte for byte the in-process one.
    ip netns exec "${NS}r" nft -f - <<'NFT'
table inet roadrig_loss {
  chain input {
    type filter hook input priority 0; policy accept;
    meta l4proto udp numgen random mod 10 == 0 drop
  }
}
NFT
    run_all
    for i in 0 1 2 3; do wait "${pids[$i]}" || fail "$(sed -n "$((i + 1))p" "$WORK/pids") failed"; done
    pids=()
    dropped=$(ip netns exec "${NS}r" nft list ruleset | sed -n 's/.*packets \([0-9]*\).*drop.*/\1/p')
    echo "host R dropped ${dropped:-?} UDP packets"
    same ;;
  plant_host_down)
    # The plant's host cut off mid-run: road, driver and monitor name the plant, the cut-off
    # plant fails too (its readers are gone), and the files are prefixes.
    run_all --set duration_s=120
    wait_rows "$WORK/dist/trace.csv" 300 60 || fail "the run did not get going"
    ip -n "${NS}p" link set eth0 down
    all_fail
    for r in road driver monitor; do
      grep -q "the plant vanished" "$WORK/$r.log" || fail "the $r did not name the plant: $(tail -n 1 "$WORK/$r.log")"
    done
    prefix ;;
  monitor_host_down|road_host_down)
    # A host's link goes down mid-run: the run fails, the lost process is named, no process
    # exits 0, and the recording stays whole-row prefixes.
    host=${MODE%%_host_down}
    [ "$host" = monitor ] && cut=m || cut=r
    run_all --set duration_s=120
    wait_rows "$WORK/dist/trace.csv" 300 60 || fail "the run did not get going"
    ip -n "$NS$cut" link set eth0 down
    if [ "$host" = monitor ]; then
      # Plant, road and driver see the monitor go; the monitor (cut off) sees the plant go.
      for i in 1 2 3; do
        if wait "${pids[$i]}"; then fail "$(sed -n "$((i + 1))p" "$WORK/pids") exited 0"; fi
      done
      grep -q "a reader of the state topic vanished by step [0-9]*\|cannot publish the state" "$WORK/plant.log" \
        || fail "the plant did not name the lost monitor: $(tail -n 2 "$WORK/plant.log")"
      if wait "${pids[0]}"; then fail "the cut-off monitor exited 0"; fi
      pids=()
    else
      all_fail
      grep -q "the road process vanished\|the driver process vanished" "$WORK/plant.log" \
        || fail "the plant did not name the lost producer: $(tail -n 2 "$WORK/plant.log")"
    fi
    prefix ;;
  kill_road|kill_driver|kill_plant|kill_monitor)
    # SIGKILL of one role on its host: the process that watches it names it (the plant a
    # producer or the monitor, the others the plant) within the bound, every other process exits
    # non-zero, the files are prefixes.
    role=${MODE#kill_}
    case $role in monitor) v=0 ;; plant) v=1 ;; road) v=2 ;; driver) v=3 ;; esac
    case $role in
      road|driver) watcher=plant; said="the $role process vanished" ;;
      monitor) watcher=plant; said="a reader of the state topic vanished by step\|cannot publish the state" ;;
      plant) watcher=road; said="the plant vanished" ;;
    esac
    run_all --set duration_s=120
    wait_rows "$WORK/dist/trace.csv" 300 60 || fail "the run did not get going"
    kill -9 "${pids[$v]}"
    killed=$(date +%s%N)
    for i in $(seq 1 250); do grep -q "failed" "$WORK/$watcher.log" && break; sleep 0.02; done
    ms=$(( ($(date +%s%N) - killed) / 1000000 ))
    grep -q "$said" "$WORK/$watcher.log" \
      || fail "the $watcher did not name the $role: $(tail -n 1 "$WORK/$watcher.log")"
    echo "the $watcher named the dead $role $ms ms after the kill"
    # The bound: the dead process's participant lease (0.6 s) confirms it, for every role
    # (runtime/node_common.h); 2 s is generous for a busy machine.
    bound=2000
    [ "$ms" -lt "$bound" ] || fail "the $watcher took $ms ms (bound $bound ms)"
    for i in 0 1 2 3; do
      [ "$i" -eq "$v" ] && continue
      if wait "${pids[$i]}"; then fail "$(sed -n "$((i + 1))p" "$WORK/pids") exited 0"; fi
    done
    pids=()
    if [ "$role" = plant ]; then
      for r in driver monitor; do
        grep -q "the plant vanished" "$WORK/$r.log" || fail "the $r did not name the plant"
      done
    fi
    prefix ;;
  mistyped_peer)
    # The monitor's host mistyped on both sides (plant's and monitor's peer lists): the monitor
    # and the others never meet, and the plant's barrier timeout says what it heard and what not.
    PEERS_OF[p]="${ADDR[r]},$NET.33"
    PEERS_OF[m]="$NET.44"
    run_all --barrier-timeout-s 6
    all_fail
    grep -q "timed out waiting for monitor. Discovered: \(road\|driver\) of run $RUN at ${ADDR[r]}" \
      "$WORK/plant.log" || fail "the plant's timeout does not say what it heard: $(tail -n 1 "$WORK/plant.log")"
    grep -q "No monitor was discovered: not started, or its host is not among the peers" \
      "$WORK/plant.log" || fail "the plant's timeout does not name the missing monitor"
    # The monitor found road and driver (their peer lists have its address), not the plant.
    grep -q "timed out waiting for plant. Discovered: .*No plant was discovered" "$WORK/monitor.log" \
      || fail "the monitor's timeout does not name the missing plant: $(tail -n 1 "$WORK/monitor.log")"
    tail -n 1 "$WORK/plant.log" ;;
  discovery_server)
    # Fast DDS's discovery server (fastdds discovery, from fastdds-tools) on host P; every
    # process finds the others through it (--discovery-server), none has --peers. Byte for byte
    # roadrig run.
    command -v fastdds > /dev/null || skip "no fastdds (fastdds-tools) for the discovery server"
    nsenter --mount="$WORK/mnt_p" ip netns exec "${NS}p" \
      fastdds discovery -i 0 -l "${ADDR[p]}" -p 11811 > "$WORK/server.log" 2>&1 &
    pids+=($!)
    echo "$! discovery server on ${ADDR[p]}" >> "$WORK/pids"
    DISCOVERY="${ADDR[p]}:11811"
    run_all  # the four after the server: pids 1-4
    for i in 1 2 3 4; do wait "${pids[$i]}" || fail "$(sed -n "$((i + 1))p" "$WORK/pids") failed"; done
    grep -q "discovery server ${ADDR[p]}:11811 (id 0)" "$WORK/plant.log" \
      || fail "the plant's first line does not name the server: $(head -n 1 "$WORK/plant.log")"
    kill "${pids[0]}" 2> /dev/null || true
    wait "${pids[0]}" 2> /dev/null || true
    pids=()
    same ;;
  doctor)
    # A plant waiting at its barrier on P; doctors on R and M at the same time. R's peer list has
    # a mistyped third address: its doctor names it and exits 1; M's doctor, its list right,
    # exits 0. Both list the plant at P and the round trip to the other doctor.
    on p plant --barrier-timeout-s 20
    doc() {  # doc HOST PEERS
      nsenter --mount="$WORK/mnt_$1" ip netns exec "$NS$1" \
        "$BIN" doctor --domain "$DOMAIN" --peers "$2" --seconds 3 > "$WORK/doctor_$1.txt" 2>&1
    }
    sleep 1
    doc r "${ADDR[p]},${ADDR[m]},$NET.99" & dr=$!
    doc m "${ADDR[p]},${ADDR[r]}" & dm=$!
    started=$(date +%s%N)
    if wait "$dr"; then fail "the doctor with a mistyped peer exited 0: $(cat "$WORK/doctor_r.txt")"; fi
    wait "$dm" || fail "the doctor with the right peers failed: $(cat "$WORK/doctor_m.txt")"
    took=$(( ($(date +%s%N) - started) / 1000000 ))
    [ "$took" -lt 8000 ] || fail "the doctors took $took ms (3 s of listening)"
    for h in r m; do
      # with the version it announced, this build's
      grep -qF "${ADDR[p]}: plant run $RUN (roadrig $("$BIN" --version))" "$WORK/doctor_$h.txt" \
        || fail "doctor on $h did not list the plant and its version: $(cat "$WORK/doctor_$h.txt")"
      grep -q "plant   run $RUN .* ready" "$WORK/doctor_$h.txt" \
        || fail "doctor on $h did not read the plant's control: $(cat "$WORK/doctor_$h.txt")"
      grep -q "round trip p50 [0-9.]* ms, p99 [0-9.]* ms" "$WORK/doctor_$h.txt" \
        || fail "doctor on $h measured no round trip: $(cat "$WORK/doctor_$h.txt")"
    done
    grep -q "problem: no answer from $NET.99" "$WORK/doctor_r.txt" || fail "the mistyped peer was not named"
    grep -q "nothing missing" "$WORK/doctor_m.txt" || fail "doctor on m: $(cat "$WORK/doctor_m.txt")"
    cat "$WORK/doctor_r.txt"
    kill "${pids[0]}"; wait "${pids[0]}" || true
    pids=() ;;
  realtime)
    # Real time across the hosts: the run completes on its deadlines, the trace whole.
    run_all --clock realtime
    for i in 0 1 2 3; do wait "${pids[$i]}" || fail "$(sed -n "$((i + 1))p" "$WORK/pids") failed"; done
    pids=()
    grep -q "in real time" "$WORK/plant.log" || fail "the plant did not run in real time"
    [ "$(wc -l < "$WORK/dist/trace.csv")" -eq "$(wc -l < "$WORK/inproc/trace.csv")" ] \
      || fail "the real-time trace is not whole"
    late=$(python3 -c "import json; p = json.load(open('$WORK/dist/summary.json'))['plant']; print(sum(i['late'] for i in p['inputs'].values()))")
    if [ "$late" -eq 0 ]; then same; else echo "$late late samples (held); the trace is whole"; fi ;;
  *) fail "unknown mode $MODE" ;;
esac
echo "PASS ($MODE)"
