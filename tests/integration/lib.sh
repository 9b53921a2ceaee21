# Shared by the integration tests: process control and checks. Source it with BIN, TOP and WORK
# set; it claims a DDS domain of its own in DOMAIN (see claim_domain).
# RUN_MONITOR may name a command prefix for the monitor (e.g. "ip netns exec NS"), MONITOR_OPTS
# options of its own (e.g. "--config display.yaml" for DDS-Security).
set -euo pipefail
pids=()
fail() { echo "FAIL: $*" >&2; exit 1; }
cleanup() {
  # TERM first, so that Fast DDS removes its shared-memory segments; KILL what lingers.
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  local deadline=$(( $(date +%s) + 3 ))
  for pid in "${pids[@]}"; do
    while kill -0 "$pid" 2>/dev/null && [ "$(date +%s)" -lt "$deadline" ]; do sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
}
trap cleanup EXIT

# The DDS participant id a service logged at start ("DDS participant id N").
participant_id() { grep -o 'DDS participant id [0-9]*' "$1" | head -1 | awk '{print $4}'; }
# A process restarted after SIGKILL must not take the killed one's ports: Fast DDS 2.9 would reset
# them unknown to the peers still writing there (services/dds/participant_id.hpp).
expect_other_ports() {
  local killed restarted
  killed=$(participant_id "$1") restarted=$(participant_id "$2")
  [ -n "$killed" ] && [ -n "$restarted" ] || fail "no participant id logged in $1 or $2"
  [ "$killed" != "$restarted" ] || fail "the restarted process took the killed one's participant id $killed"
}

# Every test run on this machine (any clone, any build, ctest -j) takes a domain nobody else
# holds: an flock on one file per domain, held by this shell (and inherited by what it starts)
# until it exits. Two runs on one fixed domain would talk to each other.
claim_domain() {
  local dir=${TMPDIR:-/tmp}/radreg-test-domains d lock start
  mkdir -p "$dir"
  start=$(( 100 + RANDOM % 133 ))
  for i in $(seq 0 132); do
    d=$(( 100 + (start - 100 + i) % 133 ))
    lock="$dir/$d.lock"
    exec {domain_fd}>>"$lock"
    if flock -n "$domain_fd"; then
      DOMAIN=$d
      return 0
    fi
    exec {domain_fd}>&-
  done
  echo "FAIL: no free DDS domain in 100..232 (all locked under $dir)" >&2
  exit 1
}
claim_domain
echo "DDS domain $DOMAIN" >&2
start() {  # start NAME CMD...: runs in the background, output to $WORK/NAME.log
  local name=$1; shift
  "$@" >"$WORK/$name.log" 2>&1 &
  pids+=($!)
  eval "pid_$name=$!"
}
# Fails unless every process named (as started with `start`) still runs: a site that ended
# before its registrar was killed was acknowledged by it, and would test nothing of a restart.
still_running() {  # still_running NAME...
  local name pid
  for name in "$@"; do
    pid=pid_$name
    kill -0 "${!pid}" 2>/dev/null || fail "$name ended before the registrar was killed (too slow a start)"
  done
}
# Runs the registrar's status query until the python condition on `s` holds, or times out.
wait_status() {  # wait_status TIMEOUT_S PY_CONDITION
  local deadline=$(( $(date +%s) + $1 ))
  while [ "$(date +%s)" -lt "$deadline" ]; do
    if ${RUN_MONITOR:-} "$BIN/radreg-monitor" ${MONITOR_OPTS:-} --domain "$DOMAIN" --once --json --status --timeout 2 >"$WORK/status.json" 2>/dev/null &&
       python3 -c "import json,sys; s=json.load(open('$WORK/status.json')); sys.exit(0 if ($2) else 1)"; then
      return 0
    fi
    sleep 0.5
  done
  echo "last status: $(cat "$WORK/status.json" 2>/dev/null)" >&2
  return 1
}
# A monitor that stays up and writes each RegistrarStatus as a JSON line to $WORK/status.jsonl:
# cheaper and quicker to read than a query per look, whose discovery takes seconds under load.
stream_status() {
  ${RUN_MONITOR:-} "$BIN/radreg-monitor" ${MONITOR_OPTS:-} --domain "$DOMAIN" --json --status \
    >"$WORK/status.jsonl" 2>"$WORK/status_stream.log" &
  pids+=($!)
}
# Waits until the python condition on `s`, the latest streamed status, holds (see stream_status).
wait_streamed_status() {  # wait_streamed_status TIMEOUT_S PY_CONDITION
  python3 - "$WORK/status.jsonl" "$WORK/status.json" "$1" "$2" <<'PY'
import json, sys, time
path, out, timeout, cond = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
deadline, s = time.monotonic() + timeout, None
while time.monotonic() < deadline:
    with open(path) as f:
        lines = [l for l in f if l.startswith("{") and l.endswith("\n")]
    if lines:
        s = json.loads(lines[-1])
        if eval(cond):
            open(out, "w").write(lines[-1])
            sys.exit(0)
    time.sleep(0.05)
print(f"last status: {json.dumps(s)}", file=sys.stderr)
sys.exit(1)
PY
}
# Runs radreg-site for sites a, b, c of deploy/config/three-site-*.yaml, with their scenario
# replaced when SCENARIO is given, until each ends; echoes the plots they published in all.
run_three_sites() {  # run_three_sites SPEED [SCENARIO]
  local speed=$1 scenario=${2:-} s i pids=()
  for s in a b c; do
    local cfg="$TOP/deploy/config/three-site-$s.yaml"
    if [ -n "$scenario" ]; then
      sed "s|^  scenario: .*|  scenario: $scenario|" "$cfg" >"$WORK/site-$s.yaml"
      cfg=$WORK/site-$s.yaml
    fi
    "$BIN/radreg-site" --config "$cfg" --domain "$DOMAIN" --speed "$speed" --run 1 >"$WORK/$s.log" 2>&1 &
    pids+=($!)
  done
  for i in 0 1 2; do wait "${pids[$i]}" || fail "site $i failed"; done
  cat "$WORK"/[abc].log | grep -o 'source ended, [0-9]* plots published' | awk '{s += $3} END {print s}'
}
# Compares the registrar's latest estimate with radreg-sim's final fused estimate.
compare_with_sim() {  # compare_with_sim SCENARIO RUN ESTIMATOR
  local scenario=$1 run=$2 estimator=$3
  "$BIN/radreg-sim" --scenario "$scenario" --runs $((run + 1)) --estimator "$estimator" --dump \
    --no-figures --threads 1 --out "$WORK/sim" >/dev/null 2>&1 || fail "radreg-sim failed"
  # The last epochs close at the registrar's idle flush: until then the latest estimate may be
  # an earlier epoch's, so look again for a while.
  local attempt
  for attempt in 1 2 3 4 5 6 7 8 9 10; do
    ${RUN_MONITOR:-} "$BIN/radreg-monitor" ${MONITOR_OPTS:-} --domain "$DOMAIN" --once --json --timeout 10 >"$WORK/bias.json" ||
      fail "no BiasEstimate"
    local rc=0
    check_final_estimate "$run" || rc=$?
    [ "$rc" -eq 0 ] && return 0
    [ "$rc" -eq 3 ] || fail "the live estimate differs from radreg-sim's"
    sleep 1
  done
  fail "the live estimate never became radreg-sim's final one"
}

check_final_estimate() {  # check_final_estimate RUN: 0 equal, 3 not the final epoch yet, else fail
  # The live service's latest estimate is that of its last epoch with co-observations; from that
  # epoch to the scenario's last step radreg-sim holds the same estimate (with asynchronous scans
  # the last steps may bring none).
  python3 - "$WORK/bias.json" "$WORK/sim/estimates.csv" "$1" <<'PY' || return $?
import csv, json, sys
bias = json.load(open(sys.argv[1]))
rows = [r for r in csv.DictReader(open(sys.argv[2])) if r["run"] == sys.argv[3] and r["estimate"] == "fused"]
last = max(int(r["k"]) for r in rows)
def at(k):
    return {(r["site"], r["component"]): (r["value"], r["sd"]) for r in rows if int(r["k"]) == k}
if not at(bias["epoch_index"]) or at(bias["epoch_index"]) != at(last):
    print(f"live estimate of epoch {bias['epoch_index']}, radreg-sim's final one is later")
    sys.exit(3)
PY
  local k rc=0
  k=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["epoch_index"])' "$WORK/bias.json")
  python3 "$(dirname "${BASH_SOURCE[0]}")/same_estimate.py" "$WORK/bias.json" "$WORK/sim/estimates.csv" "$1" "$k" || rc=$?
  [ "$rc" -eq 3 ] && return 1  # checked above: cannot be missing
  return "$rc"
}

# export_asterix SCENARIO: its run 1 as its radars would send it (radreg-sim --asterix-out),
# into $WORK/ast/<site>.ast; the export's log in $WORK/export.log.
export_asterix() {
  "$BIN/radreg-sim" --scenario "$1" --asterix-out "$WORK/ast" --asterix-run 1 \
    >"$WORK/export.log" 2>&1 || fail "radreg-sim --asterix-out: $(tail -3 "$WORK/export.log")"
}
