#!/usr/bin/env bash
# docs/ci.md's complete example, examples/ci/test_controller.sh, as a user runs it: roadrig's
# driver as the controller passes; a bound it does not meet fails the job (exit 1, a JUnit
# failure); the example driver on Cyclone DDS (where built), which does not follow the lanes,
# fails it on lane_kept.
# usage: ci_example_test.sh BIN SOURCE_DIR WORK DOMAIN [CYCLONE_DRIVER]
set -euo pipefail
BIN=$1 SRC=$2 WORK=$3 DOMAIN=$4 CYCLONE=${5:-}
export SKIP_DEFAULT_XML=1 ROADRIG=$BIN DOMAIN
rm -rf "$WORK"; mkdir -p "$WORK"; cd "$WORK"
EXAMPLE="$SRC/examples/ci/test_controller.sh"
SCENARIO="$SRC/examples/ci/lane_change.yaml"
fail() { echo "FAIL: $*" >&2; for f in "$WORK"/*/logs/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -n 3 "$f"; }; done; exit 1; }
junit() {  # junit FILE: "TESTS FAILURES"
  python3 -c 'import sys, xml.etree.ElementTree as ET
s = ET.parse(sys.argv[1]).getroot().find("testsuite"); print(s.get("tests"), s.get("failures"))' "$1"
}
"$BIN" run "$SCENARIO" --out inproc --quiet > inproc.log || fail "roadrig run: $(cat inproc.log)"

RUN_ID="c$$a" "$EXAMPLE" "$SCENARIO" "$WORK/own" > own.log 2>&1 || fail "with roadrig's driver: $(tail -n 5 own.log)"
[ "$(junit own/junit.xml)" = "6 0" ] || fail "own/junit.xml: $(cat own/junit.xml)"
cmp inproc/trace.csv own/trace.csv || fail "the example's trace is not roadrig run's"

# The same run, a bound it does not meet (expect is not part of the hash: the same processes).
sed 's/max_roll_deg: {max: 2.5}/max_roll_deg: {max: 1}/' "$SCENARIO" > tight.yaml
sed -i "s|^vehicle: ../../|vehicle: $SRC/|" tight.yaml
code=0; RUN_ID="c$$b" "$EXAMPLE" tight.yaml "$WORK/tight" > tight.log 2>&1 || code=$?
[ "$code" = 1 ] || fail "a bound not met: exit $code: $(tail -n 5 tight.log)"
grep -q "failed: 1 of 6 expectations: max_roll_deg = 1.61" tight.log || fail "not named: $(tail -n 3 tight.log)"
[ "$(junit tight/junit.xml)" = "6 1" ] || fail "tight/junit.xml: $(cat tight/junit.xml)"

if [ -n "$CYCLONE" ]; then
  export CYCLONEDDS_URI="<CycloneDDS><Domain><General><Interfaces><NetworkInterface name=\"lo\" multicast=\"true\"/></Interfaces></General><Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>120</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers><SPDPInterval>0.2s</SPDPInterval></Discovery></Domain></CycloneDDS>"
  # The example driver steers to a lateral offset of 1 m, not through the lanes: the job
  # fails on lane_kept alone, as it must for such a controller.
  code=0
  CONTROLLER="exec $CYCLONE \$ROADRIG_DOMAIN \$ROADRIG_RUN_ID \$ROADRIG_HASH \$ROADRIG_STEPS \$ROADRIG_STEP_NS $WORK/sent.txt" \
    RUN_ID="c$$c" "$EXAMPLE" "$SCENARIO" "$WORK/cyclone" > cyclone.log 2>&1 || code=$?
  [ "$code" = 1 ] || fail "with the Cyclone DDS driver: exit $code, not 1: $(tail -n 5 cyclone.log)"
  [ "$(junit cyclone/junit.xml)" = "6 1" ] || fail "cyclone/junit.xml: $(cat cyclone/junit.xml)"
  grep -q "failed: 1 of 6 expectations: lane_kept = false" cyclone.log || fail "not lane_kept: $(tail -n 3 cyclone.log)"
  [ -s sent.txt ] || fail "the Cyclone DDS driver sent nothing"
  echo "the Cyclone DDS example driver ran the CI example and failed it on lane_kept"
else
  echo "no Cyclone DDS: the example with the Cyclone DDS driver not run"
fi
echo PASS
