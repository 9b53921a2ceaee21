#!/usr/bin/env bash
# 2D Mode S radars as ASTERIX: atc-2d's run 1 written by radreg-sim --asterix-out (each 2d
# site's CAT048 with I048/090 flight level, no I048/110 height) and read back by radreg-site
# --print-plots as a 2d site: every report a plot, the same count as radreg-sim's plots of
# that run (--dump), each within half an LSB of it in time (1/128 s), range (1/256 NM),
# azimuth (2^-16 turn) and pressure altitude (25 ft), with no elevation. Wireshark's dissector
# reads the same flight levels (tshark, when installed). The same files read as 3d sites give
# nothing: every report is counted as no_height.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/asterix_lib.sh"
scenario=$TOP/deploy/scenarios/atc-2d.yaml
"$BIN/radreg-sim" --scenario "$scenario" --asterix-out "$WORK/ast" --asterix-run 1 \
  >"$WORK/export.log" 2>&1 || fail "radreg-sim --asterix-out: $(tail -3 "$WORK/export.log")"
"$BIN/radreg-sim" --scenario "$scenario" --runs 2 --dump --no-figures --threads 1 \
  --out "$WORK/sim" >/dev/null 2>&1 || fail "radreg-sim --dump failed"
sic=0
for s in R1 R2 R3 R4; do
  sic=$((sic + 1))
  asterix_site_yaml "$WORK/site-$s.yaml" "$s" "$scenario" "file: $WORK/ast/$s.ast, sac: 0, sic: $sic"
  "$BIN/radreg-site" --config "$WORK/site-$s.yaml" --print-plots >"$WORK/$s.csv" \
    2>"$WORK/$s.err" || fail "radreg-site --print-plots ($s): $(tail -3 "$WORK/$s.err")"
  python3 - "$WORK/$s.csv" "$WORK/sim/plots.csv" "$s" <<'PY' || fail "site $s: the plots read back differ"
import bisect, csv, math, sys
ours_file, sim_file, site = sys.argv[1:4]
LSB_T, LSB_R, LSB_A, LSB_H = 1 / 128, 1852 / 256, 2 * math.pi / 65536, 25 * 0.3048
ours = list(csv.DictReader(open(ours_file)))
sim = [r for r in csv.DictReader(open(sim_file)) if r["run"] == "1" and r["site"] == site]
assert len(ours) == len(sim) > 100, (len(ours), len(sim))
by_target = {}
for r in sim:
    by_target.setdefault(int(r["target"]), []).append((int(r["stamp_ns"]), r))
for v in by_target.values():
    v.sort(key=lambda x: x[0])
worst = [0.0] * 4
for o in ours:
    plots = by_target[int(o["target"])]
    stamp = int(o["stamp_ns"])
    i = bisect.bisect_left(plots, stamp, key=lambda x: x[0])
    t, s = min((plots[j] for j in (i - 1, i) if 0 <= j < len(plots)), key=lambda x: abs(x[0] - stamp))
    d = [abs(stamp - t) * 1e-9 / LSB_T,
         abs(float(o["range_m"]) - float(s["range_m"])) / LSB_R,
         abs(math.remainder(float(o["azimuth_rad"]) - float(s["azimuth_rad"]), 2 * math.pi)) / LSB_A,
         abs(float(o["pressure_altitude_m"]) - float(s["pressure_altitude_m"])) / LSB_H]
    worst = [max(a, b) for a, b in zip(worst, d)]
assert all(w <= 0.5 + 1e-6 for w in worst), worst
print(f"{site}: {len(ours)} plots, worst error in LSB (time, range, azimuth, altitude): "
      + ", ".join(f"{w:.3f}" for w in worst))
PY
done
# Wireshark reads the flight levels as radreg does.
if command -v tshark >/dev/null && command -v text2pcap >/dev/null; then
  ast_to_pcap "$WORK/ast/R1.ast" "$WORK/R1.pcap" || fail "text2pcap failed"
  tshark -r "$WORK/R1.pcap" -Y 'asterix.category == 48' -T fields -E occurrence=a -E aggregator=' ' \
    -e asterix.048_090_FL >"$WORK/R1.fl" 2>"$WORK/R1.tshark.err" || fail "tshark: $(cat "$WORK/R1.tshark.err")"
  python3 - "$WORK/R1.fl" "$WORK/R1.csv" <<'PY' || fail "tshark's flight levels differ from radreg's"
import csv, sys
fl = [float(x) for line in open(sys.argv[1]) for x in line.split()]
ours = [float(r["pressure_altitude_m"]) for r in csv.DictReader(open(sys.argv[2]))]
assert len(fl) == len(ours), (len(fl), len(ours))
worst = max(abs(f * 100 * 0.3048 - o) for f, o in zip(fl, ours))
assert worst < 1e-6, worst
print(f"tshark: {len(fl)} flight levels, as radreg reads them (worst {worst:.1e} m)")
PY
else
  echo "tshark not installed: the dissector's check not run"
fi
# Read as a 3d radar, a 2d radar's reports have no height.
sed -e '/scenario:/a\  descriptor: {lat_deg: 50.0, lon_deg: 8.6, height_m: 100, sigma_range_m: 30, sigma_azimuth_deg: 0.05, sigma_elevation_deg: 0.1, scan_period_s: 4}' \
  -e '/scenario:/d' "$WORK/site-R1.yaml" >"$WORK/site-R1-3d.yaml"
"$BIN/radreg-site" --config "$WORK/site-R1-3d.yaml" --print-plots >"$WORK/R1-3d.csv" 2>"$WORK/R1-3d.err" ||
  fail "radreg-site --print-plots (R1 as 3d): $(tail -3 "$WORK/R1-3d.err")"
[ "$(tail -n +2 "$WORK/R1-3d.csv" | wc -l)" = 0 ] || fail "a 3d reading of 2d reports gave plots"
grep -q "no_height" "$WORK/R1-3d.err" || fail "the 3d reading did not count no_height: $(tail -2 "$WORK/R1-3d.err")"
echo "PASS"
