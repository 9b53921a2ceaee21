# Shared by the ASTERIX integration tests (no DDS, no processes: source it anywhere).

# asterix_site_yaml OUT ID SCENARIO ASTERIX [MORE]: a radreg-site config with source: asterix,
# the site described by SCENARIO, ASTERIX the asterix: mapping's keys ("file: X, sac: 0, sic:
# 1"), MORE extra lines of the site: section (e.g. "  speed: 20").
asterix_site_yaml() {
  cat >"$1" <<YAML
version: 1
site:
  id: $2
  source: asterix
  scenario: $3
  asterix: {$4, date: 1970-01-01}
${5:-}
YAML
}

# ast_to_pcap AST PCAP: each data block of a recording as one UDP datagram to Wireshark's
# ASTERIX port (8600) on loopback, in a capture file (text2pcap).
ast_to_pcap() {
  python3 - "$1" "$2.txt" <<'PY'
import sys
data = open(sys.argv[1], "rb").read()
with open(sys.argv[2], "w") as out:
    at = 0
    while at < len(data):
        n = (data[at + 1] << 8) | data[at + 2]
        out.write("0000 " + " ".join(f"{b:02x}" for b in data[at:at + n]) + "\n\n")
        at += n
PY
  text2pcap -q -4 127.0.0.1,127.0.0.1 -u 8600,8600 "$2.txt" "$2"
}

# asterix_sites_yaml SCENARIO OUT: a --replay-asterix SITES.yaml from a scenario: its atmosphere
# and sites as they stand in the file, each site with SAC 0 and its SIC (its position, from 1,
# as radreg-sim --asterix-out numbers them), date 1970-01-01.
asterix_sites_yaml() {
  python3 - "$1" "$2" <<'PY'
import sys
text = open(sys.argv[1]).read()
head = ""
if "\natmosphere:" in text:
    head = text[text.index("\natmosphere:") + 1:]
    head = head[:head.index("\n") + 1]
sites = text[text.index("\nsites:") + 1:text.index("\ntargets:") + 1]
lines, sic = [], 0
for line in sites.splitlines():
    lines.append(line)
    if line.startswith("  - id: "):
        sic += 1
        lines += ["    sac: 0", f"    sic: {sic}"]
open(sys.argv[2], "w").write("version: 1\ndate: 1970-01-01\n" + head + "\n".join(lines) + "\n")
PY
}

# same_as_offline SCENARIO: the live estimate ($WORK/bias.json) against radreg-sim
# --replay-asterix of the recording in $WORK/ast with the registrar's engine settings
# ($WORK/registrar.yaml), bit for bit; $BIN, $WORK and fail from the caller.
same_as_offline() {
  asterix_sites_yaml "$1" "$WORK/sites.yaml"
  "$BIN/radreg-sim" --replay-asterix "$WORK"/ast/*.ast --sites "$WORK/sites.yaml" \
    --registrar-config "$WORK/registrar.yaml" --out "$WORK/offline" >"$WORK/offline.log" 2>&1 ||
    fail "radreg-sim --replay-asterix: $(tail -3 "$WORK/offline.log")"
  local k
  k=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["epoch_index"])' "$WORK/bias.json")
  python3 "$(dirname "${BASH_SOURCE[0]}")/same_estimate.py" "$WORK/bias.json" \
    "$WORK/offline/estimates.csv" 0 "$k" "radreg-sim --replay-asterix" ||
    fail "the offline replay of the recording differs from the live estimate"
}
