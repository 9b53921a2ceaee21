#!/usr/bin/env bash
# A packet capture of a radar's ASTERIX on two redundant lines: site A of the three-site
# scenario's run 1, written by radreg-sim as blocks, sent as UDP datagrams to 239.1.1.1:8600
# (line A) and, 3 ms later, to 239.2.2.2:8600 (line B), in one Ethernet capture with ARP and
# TCP between them (python below writes the pcap file). radreg-site reads it with asterix.pcap:
# every plot once, equal to those of the block recording, each copy counted as duplicate (the
# reports' and the CAT034 north markers': the scan's markers counted once);
# with duplicate_window_s: 0 every plot twice (what using both lines did); with destination
# set to one line, no copies at all; the same capture as pcapng alike. A capture that is none
# is refused by name.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
scenario=$TOP/deploy/scenarios/three-site.yaml
export_asterix "$scenario"
python3 - "$WORK/ast/A.ast" "$WORK/lines.pcap" <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
blocks, at = [], 0
while at < len(data):
    n = (data[at + 1] << 8) | data[at + 2]
    blocks.append(data[at:at + n])
    at += n
def ipv4_udp(dst, payload, protocol=17):
    udp = struct.pack("!HHHH", 40000, 8600, 8 + len(payload), 0) + payload
    return struct.pack("!BBHHHBBH4s4s", 0x45, 0, 20 + len(udp), 0, 0, 64, protocol, 0,
                       bytes([192, 0, 2, 7]), bytes(dst)) + udp
def ethernet(ip, ethertype=0x0800):
    return b"\x01\x00\x5e\x01\x01\x01" + b"\x02\x00\x00\x00\x00\x07" + struct.pack("!H", ethertype) + ip
with open(sys.argv[2], "wb") as out:
    out.write(struct.pack("<IHHiIII", 0xa1b2c3d4, 2, 4, 0, 0, 65535, 1))
    def frame(t_us, f):
        out.write(struct.pack("<IIII", 1_700_000_000 + t_us // 1_000_000, t_us % 1_000_000,
                              len(f), len(f)) + f)
    for i, b in enumerate(blocks):
        t = 100_000 * i
        frame(t, ethernet(ipv4_udp([239, 1, 1, 1], b)))
        frame(t + 1_000, ethernet(b"\x00" * 28, 0x0806))           # ARP
        frame(t + 2_000, ethernet(ipv4_udp([239, 1, 1, 1], b, 6)))  # TCP
        frame(t + 3_000, ethernet(ipv4_udp([239, 2, 2, 2], b)))
print(f"{len(blocks)} blocks on two lines")
PY
site_config() {  # site_config NAME ASTERIX-MAPPING
  cat >"$WORK/$1.yaml" <<YAML
version: 1
site:
  id: A
  source: asterix
  scenario: $scenario
  asterix: {$2, sac: 0, sic: 1, date: 1970-01-01}
YAML
}
print_plots() {  # print_plots NAME: the plots to NAME.csv, the log to NAME.log
  "$BIN/radreg-site" --config "$WORK/$1.yaml" --print-plots >"$WORK/$1.csv" 2>"$WORK/$1.log" ||
    fail "radreg-site --print-plots ($1): $(tail -3 "$WORK/$1.log")"
}
rows() { tail -n +2 "$WORK/$1.csv" | wc -l; }
duplicates() { grep -o '[0-9]* duplicate' "$WORK/$1.log" | tail -1 | awk '{print $1}'; }

site_config blocks "file: $WORK/ast/A.ast"
site_config both "pcap: $WORK/lines.pcap"
site_config unfiltered "pcap: $WORK/lines.pcap, duplicate_window_s: 0"
site_config line_b "pcap: $WORK/lines.pcap, destination: \"239.2.2.2:8600\""
for c in blocks both unfiltered line_b; do print_plots $c; done
n=$(rows blocks)
[ "$n" -gt 100 ] || fail "the block recording gave $n plots"
markers() { grep -o '[0-9]* north markers' "$WORK/$1.log" | tail -1 | awk '{print $1}'; }
m=$(markers blocks)
[ "${m:-0}" -gt 10 ] || fail "the block recording gave ${m:-0} north markers"
[ "$(markers both)" = "$m" ] || fail "both lines: $(markers both) north markers, $m expected (each once)"
cmp -s "$WORK/blocks.csv" "$WORK/both.csv" ||
  fail "the two lines' plots differ from the recording's: $(diff "$WORK/blocks.csv" "$WORK/both.csv" | head -3)"
[ "$(duplicates both)" = "$((n + m))" ] || fail "both lines: $(duplicates both) duplicates counted, $((n + m)) expected: $(grep ASTERIX "$WORK/both.log" | tail -1)"
grep -q "frames not IPv4 UDP" "$WORK/both.log" || fail "the ARP and TCP frames were not counted"
[ "$(rows unfiltered)" = "$((2 * n))" ] || fail "duplicate_window_s 0: $(rows unfiltered) plots, $((2 * n)) expected"
cmp -s "$WORK/blocks.csv" "$WORK/line_b.csv" || fail "line B alone differs from the recording"
[ -z "$(duplicates line_b)" ] || fail "line B alone: $(duplicates line_b) duplicates"
grep -q "datagrams to another destination" "$WORK/line_b.log" || fail "line A's datagrams were not counted as another destination"

# The same capture as pcapng (Wireshark's editcap, with tshark in the test packages).
if command -v editcap >/dev/null; then
  editcap -F pcapng "$WORK/lines.pcap" "$WORK/lines.pcapng" || fail "editcap failed"
  site_config pcapng "pcap: $WORK/lines.pcapng"
  print_plots pcapng
  cmp -s "$WORK/blocks.csv" "$WORK/pcapng.csv" || fail "the pcapng capture's plots differ"
  [ "$(duplicates pcapng)" = "$((n + m))" ] || fail "pcapng: $(duplicates pcapng) duplicates, $((n + m)) expected"
else
  echo "editcap not installed: the pcapng case not run"
fi

# What the capture and the recording hold, as a user's first look at them.
"$BIN/radreg-site" --print-sources "$WORK/lines.pcap" >"$WORK/sources.txt" 2>&1 ||
  fail "radreg-site --print-sources: $(cat "$WORK/sources.txt")"
cat "$WORK/sources.txt"
for line in "239.1.1.1:8600" "239.2.2.2:8600"; do
  grep -Eq "^  $line +[0-9]+ datagrams" "$WORK/sources.txt" || fail "--print-sources does not list $line"
done
grep -Eq "^048 +0/1 +$((2 * n)) .*I048/040 \($((2 * n))\)" "$WORK/sources.txt" ||
  fail "--print-sources does not count CAT048 0/1's $((2 * n)) records and their I048/040"
"$BIN/radreg-site" --print-sources "$WORK/ast/A.ast" >"$WORK/sources-ast.txt" 2>&1 ||
  fail "radreg-site --print-sources (blocks): $(cat "$WORK/sources-ast.txt")"
grep -Eq "^048 +0/1 +$n " "$WORK/sources-ast.txt" || fail "--print-sources (blocks): not $n CAT048 records: $(cat "$WORK/sources-ast.txt")"

echo "not a capture" >"$WORK/bad.pcap"
site_config bad "pcap: $WORK/bad.pcap"
if "$BIN/radreg-site" --config "$WORK/bad.yaml" --print-plots >/dev/null 2>"$WORK/bad.log"; then
  fail "a file that is no capture was read"
fi
grep -q "bad.pcap" "$WORK/bad.log" || fail "the refusal does not name the file: $(cat "$WORK/bad.log")"
site_config bad_destination "pcap: $WORK/lines.pcap, destination: \"239.2.2:8600\""
if "$BIN/radreg-site" --config "$WORK/bad_destination.yaml" --print-plots >/dev/null 2>"$WORK/bad_destination.log"; then
  fail "a destination that is none was accepted"
fi
grep -q "destination" "$WORK/bad_destination.log" || fail "the refusal does not name the key: $(cat "$WORK/bad_destination.log")"
echo "PASS: $n plots and $m north markers from two redundant lines in a capture, each used once ($((n + m)) duplicates counted)"
