#!/usr/bin/env bash
# One 2d Mode S radar registered against ADS-B live (deploy/scenarios/single-radar-adsb.yaml):
# the radar (its plots with the aircraft's altitude reports) and the ADS-B station each a
# radreg-site publishing its plots at its own scan times (30x real
# time), the radar's as Plot samples, the station's reports as positions in batches on
# radreg/plot_batches; every plot accepted, the
# station's kind and bias model on radreg/sites and radreg/bias, and the live estimate equal to
# radreg-sim's on the same run.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
cfg=$TOP/deploy/config
scenario=$TOP/deploy/scenarios/single-radar-adsb.yaml
sed "s|^  expected_sites: .*|  expected_sites: [R, ADSB]|" "$cfg/three-site-registrar.yaml" >"$WORK/registrar.yaml"
start registrar "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN"
# Not lib.sh's pids: the registrar started above is in it, for the cleanup to stop.
site_pids=()
for s in R ADSB; do
  sed -e "s|^  id: .*|  id: $s|" -e "s|^  scenario: .*|  scenario: $scenario|" \
    "$cfg/three-site-a.yaml" >"$WORK/site-$s.yaml"
  batch=1
  [ "$s" = ADSB ] && batch=64
  "$BIN/radreg-site" --config "$WORK/site-$s.yaml" --domain "$DOMAIN" --speed 30 --run 1 \
    --batch "$batch" >"$WORK/$s.log" 2>&1 &
  site_pids+=($!)
done
for i in 0 1; do wait "${site_pids[$i]}" || fail "site $i failed: $(tail -3 "$WORK"/*.log)"; done
total=$(cat "$WORK"/R.log "$WORK"/ADSB.log | grep -o 'source ended, [0-9]* plots published' | awk '{s += $3} END {print s}')
[ "${total:-0}" -gt 0 ] || fail "no plots published"
wait_status 30 "s['accepted'] == $total and s['sites'] == 2" || fail "not every plot accepted ($total sent)"
compare_with_sim "$scenario" 1 relinearized
python3 - "$WORK/bias.json" <<'PY' || fail "the bias estimate does not say what the station estimates"
import json, sys
b = json.load(open(sys.argv[1]))
sites = {s["site_id"]: s for s in b["sites"]}
assert sites["ADSB"]["estimated"] == [], sites["ADSB"]
assert sites["R"]["estimated"] == ["range", "azimuth", "time"], sites["R"]  # a 2d radar
assert sites["ADSB"]["sd_range_m"] == 0 and sites["R"]["sd_range_m"] > 0, sites
PY
echo "ok ($total plots: one 2d radar and one ADS-B station)"
