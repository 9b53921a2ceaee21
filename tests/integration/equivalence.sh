#!/usr/bin/env bash
# Registrar first, then sites A and B at full speed: every plot received and accepted, and the
# final estimate equals radreg-sim on the same run's plots (same seed and estimator) to 1e-9.
BIN=$1 TOP=$2 WORK=$3 ESTIMATOR=${4:-relinearized} QOS=${5:-}
# With a 5th argument every process takes its QoS from that Fast DDS XML profiles file.
[ -n "$QOS" ] && export FASTRTPS_DEFAULT_PROFILES_FILE=$QOS
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
# A live monitor with --truth, as in the demo (before, the live view ignored --truth).
start monitor "$BIN/radreg-monitor" --domain "$DOMAIN" --truth "$TOP/deploy/scenarios/zhang2013.yaml" --log-level info
start registrar "$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-$ESTIMATOR.yaml" --domain "$DOMAIN"
sleep 1
"$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed max --run 2 >"$WORK/a.log" 2>&1 &
a=$!
"$BIN/radreg-site" --config "$TOP/deploy/config/site-b.yaml" --domain "$DOMAIN" --speed max --run 2 >"$WORK/b.log" 2>&1 || fail "site B: $(cat "$WORK/b.log")"
wait $a || fail "site A: $(cat "$WORK/a.log")"
wait_status 20 "s['received'] == 800 and s['accepted'] == 800 and s['pairs'] == 400 and s['epochs_closed'] >= 100" ||
  fail "not every plot received and accepted"
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 2 "$ESTIMATOR"
# The live monitor redraws when an estimate comes: on a loaded machine its first may come late.
for _ in $(seq 1 100); do grep -q "vs the true bias of zhang2013" "$WORK/monitor.log" && break; sleep 0.2; done
grep -q "vs the true bias of zhang2013" "$WORK/monitor.log" || fail "the live monitor did not show the truth: $(tail -5 "$WORK/monitor.log")"
if [ -n "$QOS" ]; then
  grep -q "QoS of the radreg/plots reader from XML profile" "$WORK/registrar.log" || fail "profiles not applied"
  grep -q "QoS of the radreg/bias writer from XML profile" "$WORK/registrar.log" || fail "profiles not applied"
  echo "QoS from $QOS applied"
fi
echo "ok"
