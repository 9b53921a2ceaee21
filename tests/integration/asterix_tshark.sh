#!/usr/bin/env bash
# An independent check of the ASTERIX radreg writes and reads: the recordings radreg-sim
# --asterix-out makes of the three-site scenario's run 1 are decoded by Wireshark's ASTERIX
# dissector (tshark, Debian) and by radreg-site --print-plots. Every CAT048 record gives the
# same fields both ways (SAC/SIC, time of day, RHO, THETA, 3D height, Mode S address), and
# both lie within half an LSB of the plots radreg-sim generated (--dump).
set -euo pipefail
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
command -v tshark >/dev/null && command -v text2pcap >/dev/null ||
  { echo "SKIPPED: tshark and text2pcap are not installed (deploy/install-deps.sh)" >&2; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
source "$(dirname "$0")/asterix_lib.sh"
scenario=$TOP/deploy/scenarios/three-site.yaml
"$BIN/radreg-sim" --scenario "$scenario" --asterix-out "$WORK/ast" --asterix-run 1 >/dev/null 2>&1 ||
  fail "radreg-sim --asterix-out failed"
"$BIN/radreg-sim" --scenario "$scenario" --runs 2 --dump --no-figures --threads 1 \
  --out "$WORK/sim" >/dev/null 2>&1 || fail "radreg-sim --dump failed"
sic=0
for s in A B C; do
  sic=$((sic + 1))
  ast_to_pcap "$WORK/ast/$s.ast" "$WORK/$s.pcap" || fail "text2pcap failed"
  tshark -r "$WORK/$s.pcap" -Y 'asterix.category == 48' -T fields -E separator=';' \
    -E occurrence=a -E aggregator=' ' -e asterix.048_010_SAC -e asterix.048_010_SIC \
    -e asterix.048_140_VALUE -e asterix.048_040_RHO -e asterix.048_040_THETA \
    -e asterix.048_110_3DH -e asterix.048_220_VALUE -e asterix.048_020_TYP >"$WORK/$s.tshark" 2>"$WORK/$s.tshark.err" ||
    fail "tshark failed: $(cat "$WORK/$s.tshark.err")"
  asterix_site_yaml "$WORK/site-$s.yaml" "$s" "$scenario" "file: $WORK/ast/$s.ast, sac: 0, sic: $sic"
  "$BIN/radreg-site" --config "$WORK/site-$s.yaml" --print-plots >"$WORK/$s.radreg.csv" \
    2>"$WORK/$s.radreg.err" || fail "radreg-site --print-plots: $(cat "$WORK/$s.radreg.err")"
  height=$(grep -A4 "id: $s\$" "$scenario" | awk '/height_m:/ {print $2; exit}')
  python3 - "$WORK/$s.tshark" "$WORK/$s.radreg.csv" "$WORK/sim/plots.csv" "$s" "$sic" "$height" <<'PY' ||
import csv, math, sys
tshark_file, radreg_file, sim_file, site, sic, site_height = sys.argv[1:7]
sic, site_height = int(sic), float(site_height)
NM, FT, RE = 1852.0, 0.3048, 6371000.0 * 4 / 3
def wrap(a):  # radians in (-pi, pi]
    return a - 2 * math.pi if a > math.pi else a
records = []
for line in open(tshark_file):
    cols = [c.split(" ") for c in line.strip().split(";")]
    for i in range(len(cols[0])):
        sac_, sic_, tod, rho, theta, h, addr, typ = (c[i] for c in cols)
        # A report with a Mode S address is a Mode S detection: TYP 5, single Roll-Call.
        assert int(typ, 0) == 5, ("I048/020 TYP", typ)
        records.append((int(sac_, 16), int(sic_, 16), float(tod), float(rho) * NM,
                        wrap(math.radians(float(theta))), float(h) * FT, int(addr, 16)))
ours = list(csv.DictReader(open(radreg_file)))
sim = {(int(r["target"]), int(r["stamp_ns"])): r for r in csv.DictReader(open(sim_file))
       if r["run"] == "1" and r["site"] == site}
assert len(records) == len(ours), (len(records), len(ours))
worst = [0.0] * 4
for (sac_, sic_, tod, rng, az, h, addr), o in zip(records, ours):
    assert (sac_, sic_) == (0, sic), (sac_, sic_)
    assert addr == int(o["target"]), (addr, o["target"])
    stamp = int(o["stamp_ns"])
    assert abs(stamp % 86400000000000 * 1e-9 - tod) < 1e-6, (stamp, tod)
    assert abs(rng - float(o["range_m"])) < 1e-6, (rng, o["range_m"])
    assert abs(math.remainder(az - float(o["azimuth_rad"]), 2 * math.pi)) < 1e-9, (az, o["azimuth_rad"])
    # The elevation radreg derives from the height (four_thirds earth), from Wireshark's height.
    s = ((RE + h - site_height) ** 2 - rng ** 2 - RE ** 2) / (2 * rng * RE)
    assert abs(math.asin(s) - float(o["elevation_rad"])) < 1e-9, (h, o["elevation_rad"])
    # And the plot radreg-sim generated, within half an LSB.
    t = sim[(addr, round(tod * 1e9))]
    d = [abs(tod * 1e9 - int(t["stamp_ns"])) * 1e-9 / (1 / 128),
         abs(rng - float(t["range_m"])) / (NM / 256),
         abs(math.remainder(az - float(t["azimuth_rad"]), 2 * math.pi)) / (2 * math.pi / 65536),
         abs(h - (site_height + math.sqrt(float(t["range_m"]) ** 2 + RE ** 2 + 2 * float(t["range_m"]) * RE * math.sin(float(t["elevation_rad"]))) - RE)) / (25 * FT)]
    worst = [max(a, b) for a, b in zip(worst, d)]
assert all(w <= 0.5 + 1e-9 for w in worst), worst
print(f"site {site}: {len(records)} CAT048 records, Wireshark and radreg agree on every field; "
      f"largest errors against the generated plots in LSBs (time, range, azimuth, height): "
      + ", ".join(f"{w:.3f}" for w in worst))
PY
    fail "site $s: Wireshark and radreg disagree, or a field is beyond half an LSB (above)"
done
echo "ok"
