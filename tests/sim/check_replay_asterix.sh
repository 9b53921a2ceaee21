#!/usr/bin/env bash
# radreg-sim --replay-asterix: a whole network's recording offline. atc-2d-adsb's run 1 as its
# four 2d radars and its ADS-B station send it (radreg-sim --asterix-out: CAT034, CAT048 without
# I048/110, CAT021), replayed as the five block files together, as one packet capture (each
# site on its own UDP port) and as a capture with every datagram twice (two redundant lines):
# the three give the same estimates bit for bit, the copies counted as duplicates. Against
# the same plots unquantised (radreg-sim --dump) the estimate is within 0.25 sd (each radar's
# time against the unquantised one plus its stamps' mean I048/140 rounding, as in
# integration.asterix_replay). --run-per-file makes a run of each file; a site without sac and
# sic, sources no site has and a truncated capture are named.
#   check_replay_asterix.sh RADREG_SIM SOURCE_DIR WORK
set -euo pipefail
sim=$1 top=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
scenario=$top/deploy/scenarios/atc-2d-adsb.yaml
"$sim" --scenario "$scenario" --asterix-out "$out/ast" --asterix-run 1 >"$out/export.log" 2>&1 ||
  fail "radreg-sim --asterix-out: $(tail -3 "$out/export.log")"
"$sim" --scenario "$scenario" --runs 2 --dump --no-figures --threads 1 --out "$out/sim" \
  >/dev/null 2>&1 || fail "radreg-sim --dump failed"
# SITES.yaml (asterix_lib.sh), without its station, without R2's sac and sic; the captures.
source "$top/tests/integration/asterix_lib.sh"
asterix_sites_yaml "$scenario" "$out/sites.yaml"
python3 - "$out" <<'PY'
import struct, sys
out = sys.argv[1]
text = open(f"{out}/sites.yaml").read()
ids = [l.split()[-1] for l in text.splitlines() if l.startswith("  - id: ")]
# Without its last site (the station): its records belong to no site.
open(f"{out}/sites-no-station.yaml", "w").write(text[:text.index(f"  - id: {ids[-1]}")])
# Without R2's sac and sic.
open(f"{out}/sites-no-sic.yaml", "w").write(text.replace("    sac: 0\n    sic: 2\n", "", 1))
# Captures: every data block as one UDP datagram to port 8600 + SIC, in time order of the
# blocks' first records (I048/140, I034/030, I021/071), once and twice (the copy 3 ms later,
# on a second group).
def blocks(path):
    data, at = open(path, "rb").read(), 0
    while at < len(data):
        n = (data[at + 1] << 8) | data[at + 2]
        yield data[at:at + n]
        at += n
def first_time(b):
    # The first record's FSPEC and items up to its time: FRN 2 (CAT048), 3 (CAT034), 5 (CAT021).
    cat = b[0]
    fspec_end = 3
    while b[fspec_end] & 1:
        fspec_end += 1
    offset = {48: 2, 34: 2 + 1, 21: 2 + 2}[cat]  # I0xx/010 2 octets; I034/000 1; I021/040 2
    at = fspec_end + 1 + offset
    return int.from_bytes(b[at:at + 3], "big") / 128
datagrams = []
for sic, site in enumerate(ids, start=1):
    for b in blocks(f"{out}/ast/{site}.ast"):
        datagrams.append((first_time(b), sic, b))
datagrams.sort(key=lambda d: (d[0], d[1]))
def udp(src_ip, dst_ip, port, payload):
    ip_len = 20 + 8 + len(payload)
    ip = struct.pack("!BBHHHBBH4s4s", 0x45, 0, ip_len, 0, 0, 64, 17, 0, src_ip, dst_ip)
    s = sum(struct.unpack("!10H", ip))
    s = (s & 0xffff) + (s >> 16)
    ip = ip[:10] + struct.pack("!H", (~s) & 0xffff) + ip[12:]
    return ip + struct.pack("!HHHH", 40000, port, 8 + len(payload), 0) + payload
def write(path, copies):
    with open(path, "wb") as f:
        f.write(struct.pack("<IHHiIII", 0xa1b2c3d4, 2, 4, 0, 0, 65535, 101))  # raw IPv4
        for t, sic, b in datagrams:
            for k in range(copies):
                group = bytes([239, 1 + k, 1, 1])
                frame = udp(bytes([127, 0, 0, 1]), group, 8600 + sic, b)
                us = int(round((t + 0.003 * k) * 1e6))
                f.write(struct.pack("<IIII", us // 1000000, us % 1000000, len(frame), len(frame)))
                f.write(frame)
write(f"{out}/network.pcap", 1)
write(f"{out}/two-lines.pcap", 2)
PY
run() {  # run NAME ARGS...: radreg-sim --replay-asterix into $out/NAME
  local name=$1
  shift
  "$sim" --replay-asterix "$@" --out "$out/$name" >"$out/$name.log" 2>&1 ||
    fail "--replay-asterix ($name): $(tail -5 "$out/$name.log")"
}
run blocks "$out"/ast/*.ast --sites "$out/sites.yaml"
run pcap "$out/network.pcap" --sites "$out/sites.yaml"
run lines "$out/two-lines.pcap" --sites "$out/sites.yaml"
cmp -s "$out/blocks/estimates.csv" "$out/pcap/estimates.csv" ||
  fail "the capture's estimates differ from the block files': $(diff "$out/blocks/estimates.csv" "$out/pcap/estimates.csv" | head -3)"
cmp -s "$out/blocks/estimates.csv" "$out/lines/estimates.csv" ||
  fail "the two lines' estimates differ from one line's"
python3 - "$out" <<'PY' || fail "the recordings' counts (above)"
import json, sys
out = sys.argv[1]
one = json.load(open(f"{out}/pcap/summary.json"))["asterix"][0]
two = json.load(open(f"{out}/lines/summary.json"))["asterix"][0]
for site, c in one["sites"].items():
    d = two["sites"][site]
    assert c["duplicates"] == 0 and c["not_used"] == {}, (site, c)
    assert d["plots"] == c["plots"] and d["north_markers"] == c["north_markers"], (site, c, d)
    # Every report and every north marker came twice: each copy counted once.
    assert d["duplicates"] == c["plots"] + c["north_markers"], (site, c, d)
assert one["capture"]["datagrams"] * 2 == two["capture"]["datagrams"], (one["capture"], two["capture"])
print("sites:", ", ".join(f"{s} {c['plots']} plots, {c['north_markers']} north markers"
                          for s, c in one["sites"].items()))
print(f"two lines: every copy counted as a duplicate, "
      f"{sum(c['duplicates'] for c in two['sites'].values())} in all")
PY
# Against the unquantised plots' estimate (radreg-sim, run 1), at the end.
python3 - "$out/blocks/estimates.csv" "$out/sim/estimates.csv" "$out/sim/plots.csv" <<'PY' ||
import csv, sys
replay = [r for r in csv.DictReader(open(sys.argv[1])) if r["run"] == "0"]
sim = [r for r in csv.DictReader(open(sys.argv[2])) if r["run"] == "1" and r["estimate"] == "fused"]
last_r = max(int(r["k"]) for r in replay)
last_s = max(int(r["k"]) for r in sim)
got = {(r["site"], r["component"]): (float(r["value"]), float(r["sd"])) for r in replay if int(r["k"]) == last_r}
want = {(r["site"], r["component"]): (float(r["value"]), float(r["sd"])) for r in sim if int(r["k"]) == last_s}
offset, count = {}, {}
for r in csv.DictReader(open(sys.argv[3])):
    if r["run"] != "1":
        continue
    t = int(r["stamp_ns"]) % 86400000000000 * 1e-9
    offset[r["site"]] = offset.get(r["site"], 0.0) + (round(t * 128) / 128 - t)
    count[r["site"]] = count.get(r["site"], 0) + 1
worst = 0.0
for key, (v, sd) in want.items():
    g, gsd = got[key]
    if sd == 0:
        assert g == 0 and gsd == 0, (key, g, gsd)
        continue
    if key[1] == "time_s":
        v += offset[key[0]] / count[key[0]]
    off = abs(g - v) / sd
    worst = max(worst, off)
    assert off <= 0.25, (key, g, v, sd, off)
    assert abs(gsd / sd - 1) < 0.05, (key, gsd, sd)
print(f"the recording's estimate is the unquantised one within {worst:.3f} sd (limit 0.25)")
PY
  fail "the recording's estimate is not the unquantised one within the quantisation"
# A run of each file: R1 alone registers nothing against nobody; the capture is run 1.
run per_file "$out/ast/R1.ast" "$out/network.pcap" --sites "$out/sites.yaml" --run-per-file
python3 - "$out/per_file/estimates.csv" "$out/pcap/estimates.csv" <<'PY' || fail "--run-per-file"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
whole = [r for r in csv.DictReader(open(sys.argv[2]))]
second = [dict(r, run="0") for r in rows if r["run"] == "1"]
assert second == whole, "run 1 of --run-per-file is not the capture's replay"
print(f"--run-per-file: runs {sorted({r['run'] for r in rows})}")
PY
# Mistakes, named.
if "$sim" --replay-asterix "$out/network.pcap" --sites "$out/sites-no-sic.yaml" --out "$out/bad" \
  >"$out/bad.log" 2>&1; then
  fail "a site without sac and sic was accepted"
fi
grep -q "site R2 has no sac and sic" "$out/bad.log" || fail "the refusal does not name R2: $(cat "$out/bad.log")"
run no_station "$out/network.pcap" --sites "$out/sites-no-station.yaml"
grep -q "records of CAT021 from SAC/SIC 0/5 belong to no site" "$out/no_station.log" ||
  fail "the station's records were not named: $(grep -i warn "$out/no_station.log" | head -3)"
head -c 5000 "$out/network.pcap" >"$out/cut.pcap"
if "$sim" --replay-asterix "$out/cut.pcap" --sites "$out/sites.yaml" --out "$out/cut" \
  >"$out/cut.log" 2>&1; then
  fail "a truncated capture was accepted"
fi
grep -q "cut.pcap" "$out/cut.log" || fail "the truncated capture is not named: $(cat "$out/cut.log")"
echo "ok"
