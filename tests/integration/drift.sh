#!/usr/bin/env bash
# Moving biases live: the three sites of deploy/scenarios/drift.yaml (random walk, and site B's
# range 200 m up at 30 s), a registrar with the scenario's process noise and change detection.
# The change is an event on radreg/status and in the log, and the live estimate equals
# radreg-sim's.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
cfg=$TOP/deploy/config
scenario=$TOP/deploy/scenarios/drift.yaml
python3 - "$cfg/three-site-registrar.yaml" "$WORK/registrar.yaml" <<'PY'
import sys
text = open(sys.argv[1]).read()
engine = """engine:
  process_noise: {range_m: 0.5, azimuth_rad: 5.0e-6, elevation_rad: 5.0e-6}
  change_detection:
    enabled: true
    window_epochs: 15
    probability: 0.9999
    reinflate_sd: {range_m: 500, azimuth_rad: 0.005, elevation_rad: 0.005}
"""
assert "\nengine:\n" in text
open(sys.argv[2], "w").write(text.replace("\nengine:\n", "\n" + engine, 1))
PY
start registrar "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN"
total=$(run_three_sites max "$scenario")
[ "$total" -gt 0 ] || fail "no plots published"
wait_status 30 "s['accepted'] == $total and s['bias_changes'] >= 1 and s['last_bias_change'].startswith('site B ')" ||
  fail "no change of site B on radreg/status"
grep -q "bias of site B at epoch .*: a change was detected" "$WORK/registrar.log" ||
  fail "the change is not in the registrar's log"
compare_with_sim "$scenario" 1 relinearized
echo "ok (change: $(python3 -c "import json; print(json.load(open('$WORK/status.json'))['last_bias_change'])"))"
