#!/usr/bin/env bash
# The three-site scenario's run 1 written by radreg-sim as ASTERIX (CAT034 north markers, CAT048
# reports: what the radars would send) and replayed by three radreg-site processes with
# source: asterix into the registrar. The live estimate equals the one from the same plots
# unquantised (radreg-sim, the CSV path) within 0.25 of its sd: CAT048's quantisation (LSB
# 7.2 m, 0.0055 deg, 25 ft; sd LSB/sqrt 12 = 2.1 m, 2.8e-5 rad, 2.2 m) is 1-3 % of these radars'
# noise (120-200 m, 0.05-0.08 deg), so it moves the estimate by a few percent of its sd.
#   asterix_replay.sh BIN TOP WORK [SCENARIO LIMIT SITE...]: another scenario of the same engine
#   settings, the limit in sd, and its sites. atc-2d.yaml 0.25 R1 R2 R3 R4: four 2d radars, each
#   report's flight level in I048/090 and no height; a parameter a site's bias model fixes is 0
#   both ways. atc-2d-adsb.yaml 0.25 R1 R2 R3 R4 ADSB: the same radars and an ADS-B station's
#   CAT021 reports (I021/071, I021/131, I021/140, NACp in I021/090): every bias absolute.
#   These radars are precise (30-40 m, range sd 1 m and time sd 3-6 ms after 10 min with
#   ADS-B), and I048/140's 1/128 s is as large as the time's sd: each radar plots a scan's
#   targets at one instant, so all its stamps share one rounding, a clock offset of up to half
#   an LSB that its time bias (a 2d radar's default model) takes up. The time is compared with
#   the unquantised one plus that site's mean rounding; the rest with the unquantised estimate.
#   Before 2d radars estimated their time, the rounding moved R3's range by 0.29 sd
#   (docs/asterix.md).
BIN=$1 TOP=$2 WORK=$3
scenario=$TOP/deploy/scenarios/${4:-three-site.yaml}
limit=${5:-0.25}
sites=("${@:6}")
[ ${#sites[@]} -gt 0 ] || sites=(A B C)
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/asterix_lib.sh"
export_asterix "$scenario"
grep -o "site .*" "$WORK/export.log"
# --dump writes the Monte Carlo's plots.csv, which --asterix-out does not run: refused, by name.
if "$BIN/radreg-sim" --scenario "$scenario" --asterix-out "$WORK/ast2" --dump \
  >"$WORK/pair.log" 2>&1; then
  fail "radreg-sim --asterix-out with --dump was not refused"
fi
grep -q -- "--dump" "$WORK/pair.log" || fail "the refusal does not name --dump: $(cat "$WORK/pair.log")"
[ ! -e "$WORK/ast2" ] || fail "the refused --asterix-out wrote $WORK/ast2"
sic=0
for s in "${sites[@]}"; do
  sic=$((sic + 1))
  asterix_site_yaml "$WORK/site-$s.yaml" "$s" "$scenario" "file: $WORK/ast/$s.ast, sac: 0, sic: $sic" \
    "  speed: 20"
done
expected=$(IFS=,; echo "${sites[*]}")
sed "s|^  expected_sites: .*|  expected_sites: [${expected//,/, }]|" \
  "$TOP/deploy/config/three-site-registrar.yaml" >"$WORK/registrar.yaml"
start registrar "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN"
sleep 1
for s in "${sites[@]}"; do
  start "site$s" "$BIN/radreg-site" --config "$WORK/site-$s.yaml" --domain "$DOMAIN"
done
for s in "${sites[@]}"; do
  pid=pid_site$s
  wait "${!pid}" || fail "site $s: $(tail -3 "$WORK/site$s.log")"
  grep -o "ASTERIX .*" "$WORK/site$s.log" | tail -1
  grep -q "not used: none" "$WORK/site$s.log" || fail "site $s could not use all of its recording"
done
"$BIN/radreg-sim" --scenario "$scenario" --runs 2 --dump --no-figures --threads 1 \
  --out "$WORK/sim" >/dev/null 2>&1 || fail "radreg-sim failed"
ok=0
for _ in $(seq 10); do
  "$BIN/radreg-monitor" --domain "$DOMAIN" --once --json --timeout 10 >"$WORK/bias.json" || fail "no BiasEstimate"
  if python3 "$(dirname "$0")/near_unquantised.py" "$WORK/bias.json" "$WORK/sim" "$limit"; then
    ok=1
    break
  fi
  sleep 1
done
[ "$ok" -eq 1 ] || fail "the estimate from ASTERIX input is not radreg-sim's within the quantisation"
# The same recording offline, the sites' files together (radreg-sim --replay-asterix, the
# registrar's engine settings): the live estimate, bit for bit.
same_as_offline "$scenario"
echo "ok"
