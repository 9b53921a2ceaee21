#!/usr/bin/env bash
# One 2d Mode S radar registered against ADS-B live (deploy/scenarios/single-radar-adsb.yaml):
# the radar (its plots with the aircraft's altitude reports) and the ADS-B station each a
# radreg-site publishing its plots at its own scan times (30x real
# time), the radar's as Plot samples, the station's reports as positions in batches on
# radreg/plot_batches; every plot accepted, the
# station's kind and bias model on radreg/sites and radreg/bias, and the live estimate equal to
# radreg-sim's on the same run, range gain and time bias included.
#   adsb.sh BIN TOP WORK [SCENARIO MODEL]: SCENARIO in deploy/scenarios (default
#   single-radar-adsb.yaml), MODEL the radar's parameters as radreg/bias names them, comma
#   separated (default range,azimuth,time: a 2d radar's default model).
BIN=$1 TOP=$2 WORK=$3 SCENARIO=${4:-single-radar-adsb.yaml} MODEL=${5:-range,azimuth,time}
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
cfg=$TOP/deploy/config
scenario=$TOP/deploy/scenarios/$SCENARIO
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
python3 - "$WORK/bias.json" "$MODEL" <<'PY' || fail "the bias estimate does not say what each site estimates"
import json, sys
b = json.load(open(sys.argv[1]))
model = sys.argv[2].split(",")
names = [s["site_id"] for s in b["sites"]]
sites = {s["site_id"]: s for s in b["sites"]}
assert sites["ADSB"]["estimated"] == [], sites["ADSB"]
assert sites["R"]["estimated"] == model, (sites["R"]["estimated"], model)
assert sites["ADSB"]["sd_range_m"] == 0 and sites["R"]["sd_range_m"] > 0, sites
r = names.index("R")
for c, name in (("range_gain", "range_gain"), ("time_s", "time")):
    assert (b["sd_" + c][r] > 0) == (name in model), (c, b["sd_" + c][r], model)
# The weakest direction with all five components, a unit vector in the estimated ones.
w = b["weakest_directions"][5 * r:5 * r + 5]
assert len(b["weakest_directions"]) == 5 * len(names), b["weakest_directions"]
assert abs(sum(x * x for x in w) - 1) < 1e-9, w
for k, name in enumerate(("range", "azimuth", "elevation", "range_gain", "time")):
    assert name in model or w[k] == 0, (name, w)
print("radar", sites["R"]["estimated"], "information ratio", sites["R"]["information_ratio"],
      "weakest direction", w)
PY
# The monitor's table names each site's weakest component (a station estimates nothing: "-").
"$BIN/radreg-monitor" --domain "$DOMAIN" --once --timeout 10 >"$WORK/monitor.txt" ||
  fail "radreg-monitor --once failed"
grep -Eq '^site .* info/prior weakest$' "$WORK/monitor.txt" || fail "no weakest column: $(cat "$WORK/monitor.txt")"
grep -Eq '^R .* (range_m|azimuth_rad|range_gain|time_s)$' "$WORK/monitor.txt" ||
  fail "the radar's weakest component is not named: $(cat "$WORK/monitor.txt")"
grep -Eq '^ADSB .* -$' "$WORK/monitor.txt" || fail "the station's row: $(cat "$WORK/monitor.txt")"
echo "ok ($total plots: one 2d radar ($MODEL) and one ADS-B station)"
