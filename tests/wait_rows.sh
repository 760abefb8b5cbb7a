# Sourced by the tests that start real processes (tests/distributed, tests/lab).
# wait_rows FILE N [SECONDS]: until FILE has more than N lines (30 s by default), without a busy
# wait (50 ms naps); false at the timeout.
wait_rows() {
  local i
  for i in $(seq 1 $(( ${3:-30} * 20 ))); do
    [ -f "$1" ] && [ "$(wc -l < "$1")" -gt "$2" ] && return 0
    sleep 0.05
  done
  return 1
}
