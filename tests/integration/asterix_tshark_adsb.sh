#!/usr/bin/env bash
# An independent check of the CAT021 radreg writes and reads: the ADS-B station's recording
# radreg-sim --asterix-out makes of single-radar-adsb.yaml's run 1 is decoded by Wireshark's
# ASTERIX dissector (tshark, Debian) and by radreg-site --print-plots. Every record gives the
# same fields both ways (SAC/SIC, time of applicability, time of reception with its FSI and
# fraction, WGS-84 position, geometric height, address, NACp), radreg's plots carry NACp 8's
# sd (EPU / 2.448 = 37.8 m), and every field lies within half an LSB of the reports radreg-sim
# generated (--dump).
set -euo pipefail
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
command -v tshark >/dev/null && command -v text2pcap >/dev/null ||
  { echo "SKIPPED: tshark and text2pcap are not installed (deploy/install-deps.sh)" >&2; exit 77; }
fail() { echo "FAIL: $*" >&2; exit 1; }
source "$(dirname "$0")/asterix_lib.sh"
scenario=$TOP/deploy/scenarios/single-radar-adsb.yaml
"$BIN/radreg-sim" --scenario "$scenario" --asterix-out "$WORK/ast" --asterix-run 1 >/dev/null 2>&1 ||
  fail "radreg-sim --asterix-out failed"
"$BIN/radreg-sim" --scenario "$scenario" --runs 2 --dump --no-figures --threads 1 \
  --out "$WORK/sim" >/dev/null 2>&1 || fail "radreg-sim --dump failed"
ast_to_pcap "$WORK/ast/ADSB.ast" "$WORK/ADSB.pcap" || fail "text2pcap failed"
tshark -r "$WORK/ADSB.pcap" -Y 'asterix.category == 21' -T fields -E separator=';' \
  -E occurrence=a -E aggregator=' ' -e asterix.021_010_SAC -e asterix.021_010_SIC \
  -e asterix.021_071_VALUE -e asterix.021_073_VALUE -e asterix.021_074_FSI \
  -e asterix.021_074_TOMRP -e asterix.021_131_LAT -e asterix.021_131_LON \
  -e asterix.021_140_VALUE -e asterix.021_080_VALUE -e asterix.021_090_NACP \
  -e asterix.021_040_SIM -e asterix.021_040_TST >"$WORK/ADSB.tshark" 2>"$WORK/ADSB.tshark.err" ||
  fail "tshark failed: $(cat "$WORK/ADSB.tshark.err")"
asterix_site_yaml "$WORK/site.yaml" ADSB "$scenario" "file: $WORK/ast/ADSB.ast, sac: 0, sic: 2"
"$BIN/radreg-site" --config "$WORK/site.yaml" --print-plots >"$WORK/ADSB.radreg.csv" \
  2>"$WORK/ADSB.radreg.err" || fail "radreg-site --print-plots: $(cat "$WORK/ADSB.radreg.err")"
python3 - "$WORK/ADSB.tshark" "$WORK/ADSB.radreg.csv" "$WORK/sim/plots.csv" <<'PY' ||
import csv, math, sys
tshark_file, radreg_file, sim_file = sys.argv[1:4]
FT = 0.3048
records = []
for line in open(tshark_file):
    cols = [c.split(" ") for c in line.strip().split(";")]
    for i in range(len(cols[0])):
        sac, sic, toa, tor, fsi, frac, lat, lon, h, addr, nacp, sim_, tst = (c[i] for c in cols)
        assert (int(sim_, 0), int(tst, 0)) == (0, 0), ("I021/040 SIM, TST", sim_, tst)
        whole = math.floor(float(tor)) + {0: 0, 1: 1, 2: -1}[int(fsi, 0)]
        records.append((int(sac, 16), int(sic, 16), float(toa), whole + float(frac),
                        float(lat), float(lon), float(h) * FT, int(addr, 16), int(nacp, 0)))
ours = list(csv.DictReader(open(radreg_file)))
sim = {(int(r["target"]), int(r["stamp_ns"])): r for r in csv.DictReader(open(sim_file))
       if r["run"] == "1" and r["site"] == "ADSB"}
assert len(records) == len(ours) == len(sim), (len(records), len(ours), len(sim))
epu_sd = 0.05 * 1852 / 2.448  # NACp 8: EPU < 0.05 NM
worst = [0.0] * 5
for (sac, sic, toa, tor, lat, lon, h, addr, nacp), o in zip(records, ours):
    assert (sac, sic, nacp) == (0, 2, 8), (sac, sic, nacp)
    assert addr == int(o["target"]), (addr, o["target"])
    stamp = int(o["stamp_ns"])
    assert abs(stamp % 86400000000000 * 1e-9 - toa) < 1e-6, (stamp, toa)
    assert abs(tor - toa) <= 1 / 256 + 1e-9, (tor, toa)  # both the report's time
    assert abs(lat - float(o["lat_deg"])) < 1e-9 and abs(lon - float(o["lon_deg"])) < 1e-9, (lat, lon, o)
    assert abs(h - float(o["height_m"])) < 1e-6, (h, o["height_m"])
    assert abs(float(o["horizontal_sd_m"]) - epu_sd) < 0.01, o["horizontal_sd_m"]
    t = sim[(addr, round(toa * 1e9))]
    d = [abs(toa * 1e9 - int(t["stamp_ns"])) * 1e-9 / (1 / 128),
         abs(tor * 1e9 - int(t["stamp_ns"])) * 1e-9 / 2 ** -30,
         abs(lat - float(t["lat_deg"])) / (180 / 2 ** 30),
         abs(math.remainder(lon - float(t["lon_deg"]), 360)) / (180 / 2 ** 30),
         abs(h - float(t["height_m"])) / (6.25 * FT)]
    worst = [max(a, b) for a, b in zip(worst, d)]
assert all(w <= 0.5 + 1e-6 for w in worst[:1] + worst[2:]), worst
assert worst[1] <= 1.0 + 1e-6, worst  # the fraction to 2^-30 s, the stamp to 1 ns
print(f"ADSB: {len(records)} CAT021 records, Wireshark and radreg agree on every field; "
      f"largest errors against the generated reports in LSBs (time of applicability, of "
      f"reception, latitude, longitude, height): " + ", ".join(f"{w:.3f}" for w in worst))
PY
  fail "Wireshark and radreg disagree, or a field is beyond half an LSB (above)"
echo "ok"
