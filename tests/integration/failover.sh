#!/usr/bin/env bash
# Failover: a primary registrar (rank 0) and a standby (rank 1) take the same plots; only the
# primary publishes radreg/bias. The primary is killed with SIGKILL mid-run: the standby takes
# over, a monitor that never restarts keeps receiving (the longest gap between the estimates it
# got is printed and bounded), and the final estimate equals radreg-sim's.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
CONFIG=$TOP/tests/fixtures/registrar-relinearized.yaml
start primary "$BIN/radreg-registrar" --config "$CONFIG" --domain "$DOMAIN" --id primary --rank 0
start standby "$BIN/radreg-registrar" --config "$CONFIG" --domain "$DOMAIN" --id standby --rank 1
start monitor "$BIN/radreg-monitor" --domain "$DOMAIN" --json --every 0
sleep 1
start a "$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed 5 --run 2
start b "$BIN/radreg-site" --config "$TOP/deploy/config/site-b.yaml" --domain "$DOMAIN" --speed 5 --run 2
# Wait until the primary has published for a while.
deadline=$(( $(date +%s) + 30 ))
until [ "$(grep -c '"registrar_id":"primary"' "$WORK/monitor.log" || true)" -ge 4 ]; do
  [ "$(date +%s)" -lt "$deadline" ] || fail "the primary never published: $(tail -3 "$WORK/primary.log")"
  sleep 0.2
done
grep -q '"registrar_id":"standby"' "$WORK/monitor.log" && fail "the standby published while the primary was alive"
grep -q "stands by: registrar primary (rank 0) publishes" "$WORK/standby.log" || fail "the standby did not stand by: $(tail -5 "$WORK/standby.log")"
kill -KILL "$pid_primary"
wait "$pid_primary" 2>/dev/null || true
killed_ns=$(date +%s%N)
wait "$pid_a" || fail "site A: $(cat "$WORK/a.log")"
wait "$pid_b" || fail "site B: $(cat "$WORK/b.log")"
grep -q "registrar standby (rank 1) takes over publishing radreg/bias" "$WORK/standby.log" ||
  fail "the standby did not take over: $(tail -5 "$WORK/standby.log")"
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 2 relinearized
python3 -c "import json; j=json.load(open('$WORK/bias.json')); assert j['registrar_id'] == 'standby', j['registrar_id']" ||
  fail "the final estimate is not the standby's"
# The monitor's view: publications in the order received, across the kill.
python3 - "$WORK/monitor.log" "$killed_ns" <<'PY'
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1]) if l.startswith("{")]
killed = int(sys.argv[2])
stamps = [r["published_ns"] for r in rows]
gaps = [(b - a) / 1e9 for a, b in zip(stamps, stamps[1:])]
first_standby = next(r["published_ns"] for r in rows if r["registrar_id"] == "standby")
longest = max(gaps)
print(f"monitor got {len(rows)} estimates; the standby's first {(first_standby - killed) / 1e9:.2f} s after the kill; longest gap between estimates {longest:.2f} s")
sys.exit(0 if longest < 8.0 else 1)
PY
[ $? -eq 0 ] || fail "the monitor waited too long for an estimate"
echo "ok"
