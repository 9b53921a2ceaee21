#!/usr/bin/env bash
# The 3-site example configs: registrar + sites A, B, C on the three-site scenario; every plot
# accepted and the estimate equals radreg-sim's (co-observations of 2 and 3 sites).
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
cfg=$TOP/deploy/config
start registrar "$BIN/radreg-registrar" --config "$cfg/three-site-registrar.yaml" --domain "$DOMAIN"
total=$(run_three_sites max)
[ "$total" -gt 0 ] || fail "no plots published"
wait_status 30 "s['accepted'] == $total and s['sites'] == 3" || fail "not every plot accepted ($total sent)"
compare_with_sim "$TOP/deploy/scenarios/three-site.yaml" 1 relinearized
echo "ok ($total plots from 3 sites)"
