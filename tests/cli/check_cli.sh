#!/usr/bin/env bash
# Pass/fail runs (docs/ci.md): the expect block judged at the end of `roadrig run` and `roadrig
# launch` and by `roadrig check DIR`, each expectation with its value, exit 1 on a failure, 2 on
# bad input, JUnit XML.
# usage: check_cli.sh BIN SOURCE_DIR WORK DOMAIN
set -euo pipefail
BIN=$1 SRC=$2 WORK=$3 DOMAIN=$4
export SKIP_DEFAULT_XML=1
rm -rf "$WORK"; mkdir -p "$WORK"; cd "$WORK"
DLC="$SRC/scenarios/dlc_closed_loop_60kph.yaml"
STEP="$SRC/scenarios/paper/step.yaml"
GOOD='expect={max_ay_m_per_s2: {max: 6}, lane_kept: true, recording_complete: true, deadline_misses: {max: 0}, held_steps: {max: 0}}'
fail() { echo "FAIL: $*" >&2; exit 1; }
code_of() { local c=0; "$@" > "$WORK/out.log" 2>&1 || c=$?; echo "$c"; }
junit_count() {  # junit_count FILE: "TESTS FAILURES" of its one test suite
  python3 - "$1" <<'PY'
import sys, xml.etree.ElementTree as ET
s = ET.parse(sys.argv[1]).getroot().find("testsuite")
cases = s.findall("testcase")
assert int(s.get("tests")) == len(cases)
assert int(s.get("failures")) == sum(1 for c in cases if c.find("failure") is not None)
print(s.get("tests"), s.get("failures"))
PY
}

# A run that meets its expectations: exit 0, the same trace and parameter hash as without them.
"$BIN" run "$DLC" --out plain --quiet > /dev/null
[ "$(code_of "$BIN" run "$DLC" --set "$GOOD" --out good --quiet --junit good.xml)" = 0 ] \
  || fail "a run within its expectations: $(cat out.log)"
grep -q "expect lane_kept *passed  true" out.log || fail "lane_kept not judged: $(cat out.log)"
cmp plain/trace.csv good/trace.csv || fail "the expect block changed the trace"
python3 - plain/summary.json good/summary.json <<'PY' || fail "summary.json: more than the expect block differs"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
assert "expect" not in a and b.pop("expect")["lane_kept"] is True
assert a == b
PY
[ "$(junit_count good.xml)" = "5 0" ] || fail "good.xml: $(cat good.xml)"

# One that does not: exit 1, the failed one named with its value, the recording kept.
[ "$(code_of "$BIN" run "$DLC" --set "$GOOD" --set expect.max_ay_m_per_s2.max=5 --out tight --quiet --junit tight.xml)" = 1 ] \
  || fail "a run beyond its expectations did not exit 1: $(cat out.log)"
grep -q "failed: 1 of 5 expectations: max_ay_m_per_s2 = 5.32" out.log || fail "not named: $(cat out.log)"
cmp plain/trace.csv tight/trace.csv || fail "the failed run's trace is not whole"
[ "$(junit_count tight.xml)" = "5 1" ] || fail "tight.xml: $(cat tight.xml)"
grep -q 'name="max_ay_m_per_s2">' tight.xml || fail "tight.xml names no failure: $(cat tight.xml)"

# Too fast for the lanes: at 80 km/h the return lane asks for more grip than the tyres have.
[ "$(code_of "$BIN" run "$DLC" --set "$GOOD" --set speed_mps=22.222222222222221 --out fast --quiet)" = 1 ] \
  || fail "80 km/h kept the lanes? $(cat out.log)"
grep -q "expect lane_kept *FAILED  false (the footprint reached" out.log || fail "lane not failed: $(cat out.log)"

# roadrig check on any recording: its own expectations, or a file's.
[ "$(code_of "$BIN" check good)" = 0 ] || fail "check good: $(cat out.log)"
[ "$(code_of "$BIN" check tight --junit again.xml)" = 1 ] || fail "check tight: $(cat out.log)"
cmp tight.xml again.xml || fail "check and run wrote other JUnit XML"
[ "$(code_of "$BIN" check plain)" = 2 ] || fail "check of a run without expectations: $(cat out.log)"
grep -q "plain/summary.json.*expect.*missing" out.log || fail "not said: $(cat out.log)"
printf 'max_ay_m_per_s2: {min: 5, max: 5.5}\nmin_fz_n: {min: 1000}\n' > bounds.yaml
[ "$(code_of "$BIN" check plain --expect bounds.yaml --junit bounds.xml)" = 0 ] || fail "--expect: $(cat out.log)"
[ "$(junit_count bounds.xml)" = "2 0" ] || fail "bounds.xml"
[ "$(code_of "$BIN" check plain --expect "$STEP")" = 2 ] || fail "a scenario without expect as --expect"
grep -q "step.yaml: expect: missing: a scenario without an expect block" out.log || fail "not said: $(cat out.log)"
printf 'lane_kept: true\n' > lane.yaml
"$BIN" run "$STEP" --out step --quiet > /dev/null
[ "$(code_of "$BIN" check step --expect lane.yaml)" = 2 ] || fail "lane_kept of an open-loop run"
grep -q "lane.yaml: lane_kept: needs the closed-loop driver" out.log || fail "not named: $(cat out.log)"
printf 'max_ayy: {max: 1}\n' > typo.yaml
[ "$(code_of "$BIN" check step --expect typo.yaml)" = 2 ] || fail "a typo"
grep -q "typo.yaml: max_ayy: unknown expectation" out.log || fail "not named: $(cat out.log)"
[ "$(code_of "$BIN" run "$STEP" --set 'expect={max_ay_m_per_s2: {max: x}}' --out bad --quiet)" = 2 ] \
  || fail "a broken expect block ran"
grep -q "expect.max_ay_m_per_s2.max: expected a number" out.log || fail "not named: $(cat out.log)"
[ -e bad/trace.csv ] && fail "a broken expect block ran"
# --junit with nothing to judge, or a broken --expect file: refused before the run.
[ "$(code_of "$BIN" run "$STEP" --out nojudge --quiet --junit nojudge.xml)" = 2 ] || fail "--junit without expectations ran"
grep -q "nothing to judge: .*step.yaml has no expect block" out.log || fail "not said: $(cat out.log)"
[ -e nojudge/trace.csv ] && fail "--junit without expectations ran"
[ "$(code_of "$BIN" run "$STEP" --out nojudge --quiet --expect typo.yaml)" = 2 ] || fail "a broken --expect ran"
[ -e nojudge/trace.csv ] && fail "a broken --expect ran"
# --junit onto the run's own files, or where it cannot be written: refused before the run.
good_summary=$(cat good/summary.json)
[ "$(code_of "$BIN" run "$DLC" --set "$GOOD" --out good --quiet --junit good/summary.json)" = 2 ] \
  || fail "--junit onto the run's summary.json ran"
grep -q "junit good/summary.json: is the run's own file" out.log || fail "not said: $(cat out.log)"
[ "$(cat good/summary.json)" = "$good_summary" ] || fail "the refused run touched good/summary.json"
[ "$(code_of "$BIN" check good --junit good/trace.csv)" = 2 ] || fail "check --junit onto trace.csv"
[ "$(code_of "$BIN" run "$DLC" --set "$GOOD" --out unwritable --quiet --junit /proc/junit.xml)" = 2 ] \
  || fail "an unwritable --junit ran"
grep -q "junit /proc/junit.xml: cannot be written" out.log || fail "not said: $(cat out.log)"
[ -e unwritable/trace.csv ] && fail "an unwritable --junit ran"
touch a_file
[ "$(code_of "$BIN" run "$STEP" --out a_file --quiet)" = 2 ] || fail "--out onto a file ran"
grep -q "out a_file: is a file, not a folder" out.log || fail "not said: $(cat out.log)"
# A trace changed after the run: the recording is not complete.
cp -r good changed
echo >> changed/trace.csv  # one byte more
[ "$(code_of "$BIN" check changed)" = 1 ] || fail "a changed trace passed"
grep -q "recording_complete *FAILED  false (trace.csv is not the file" out.log || fail "not said: $(cat out.log)"

# roadrig launch judges its recording too (the plant's account: no held step, no miss).
[ "$(code_of "$BIN" launch "$DLC" --set "$GOOD" --domain "$DOMAIN" --out dist --quiet --junit dist.xml)" = 0 ] \
  || fail "launch: $(cat out.log)"
[ "$(junit_count dist.xml)" = "5 0" ] || fail "dist.xml: $(cat dist.xml)"
cmp plain/trace.csv dist/trace.csv || fail "the launch's trace is not roadrig run's"
[ "$(code_of "$BIN" launch "$DLC" --set "$GOOD" --set expect.held_steps.max=-1 --domain "$DOMAIN" --out dist2 --quiet)" = 1 ] \
  || fail "launch with an expectation it cannot meet: $(cat out.log)"
grep -q "held_steps = 0, expected at most -1" out.log || fail "not named: $(cat out.log)"
echo "PASS"
