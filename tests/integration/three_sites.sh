#!/usr/bin/env bash
# The 3-site example configs: registrar + sites A, B, C on the three-site scenario; every plot
# accepted and the estimate equals radreg-sim's (co-observations of 2 and 3 sites).
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
cfg=$TOP/deploy/config
start registrar "$BIN/radreg-registrar" --config "$cfg/three-site-registrar.yaml" --domain "$DOMAIN"
site_pids=()
for s in a b c; do
  "$BIN/radreg-site" --config "$cfg/three-site-$s.yaml" --domain "$DOMAIN" --speed max --run 1 >"$WORK/$s.log" 2>&1 &
  site_pids+=($!)
done
for i in 0 1 2; do wait "${site_pids[$i]}" || fail "site $i failed"; done
total=$(cat "$WORK"/[abc].log | grep -o 'source ended, [0-9]* plots published' | awk '{s += $3} END {print s}')
[ "$total" -gt 0 ] || fail "no plots published"
wait_status 30 "s['accepted'] == $total and s['sites'] == 3" || fail "not every plot accepted ($total sent)"
compare_with_sim "$TOP/deploy/scenarios/three-site.yaml" 1 relinearized
echo "ok ($total plots from 3 sites)"
