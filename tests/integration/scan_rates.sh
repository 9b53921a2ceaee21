#!/usr/bin/env bash
# Time alignment live: three sites scanning every 4, 5 and 6 s at their own phases (one with
# stamp jitter), each radreg-site publishing its plots at its own scan times (20x real time);
# every plot accepted and the live estimate equals radreg-sim's on the same run.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
cfg=$TOP/deploy/config
scenario=$TOP/tests/fixtures/three-site-scans.yaml
start registrar "$BIN/radreg-registrar" --config "$cfg/three-site-registrar.yaml" --domain "$DOMAIN"
total=$(run_three_sites 20 "$scenario")
[ "$total" -gt 0 ] || fail "no plots published"
wait_status 30 "s['accepted'] == $total and s['sites'] == 3" || fail "not every plot accepted ($total sent)"
compare_with_sim "$scenario" 1 relinearized
echo "ok ($total plots from 3 sites at 4, 5 and 6 s)"
