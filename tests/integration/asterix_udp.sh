#!/usr/bin/env bash
# Live ASTERIX over UDP multicast, in a network namespace of the test's own (multicast on its
# loopback only): the three-site scenario's run 1 as CAT034/CAT048 datagrams sent scan by scan
# at 20x real time to one group and port per radar; three radreg-site processes (source:
# asterix, udp, the group joined on 127.0.0.1) publish them as they come. Malformed datagrams
# sent to site A first (a short block, a length beyond the datagram, an unknown category) are
# counted by reason and change nothing. Every plot reaches the registrar and the estimate is
# the unquantised one within 0.25 sd, as for a recording (integration.asterix_replay), and
# radreg-sim --replay-asterix's of the same recording bit for bit.
#   asterix_udp.sh BIN TOP WORK [SCENARIO SITE...]: another scenario and its sites, the
#   datagrams paced by their records' time of day. atc-2d-adsb.yaml R1 R2 R3 R4 ADSB: four 2d
#   radars' CAT034/CAT048 and an ADS-B station's CAT021 (each radar's time against the
#   unquantised one plus its stamps' mean I048/140 rounding, as in asterix_replay.sh).
BIN=$1 TOP=$2 WORK=$3
scenario=$TOP/deploy/scenarios/${4:-three-site.yaml}
sites=("${@:5}")
[ ${#sites[@]} -gt 0 ] || sites=(A B C)
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
source "$(dirname "$0")/asterix_lib.sh"
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null; then
  echo "SKIP: network namespaces need root and iproute2"
  exit 77
fi
ns=rr-ast-$DOMAIN
teardown() {
  cleanup
  ip netns del "$ns" 2>/dev/null || true
}
trap teardown EXIT
ip netns add "$ns"
ip -n "$ns" link set lo multicast on
ip -n "$ns" link set lo up
ip -n "$ns" route add 224.0.0.0/4 dev lo
in_ns() { ip netns exec "$ns" "$@"; }
export RUN_MONITOR="ip netns exec $ns"
export_asterix "$scenario"
sent=$(grep -Eo '[0-9]+ CAT0(21|48) reports' "$WORK/export.log" | awk '{s += $1} END {print s}')
sic=0
for s in "${sites[@]}"; do
  sic=$((sic + 1))
  asterix_site_yaml "$WORK/site-$s.yaml" "$s" "$scenario" \
    "udp: \"239.255.48.1:$((8600 + sic))\", interface: 127.0.0.1, sac: 0, sic: $sic"
done
expected=$(IFS=,; echo "${sites[*]}")
sed "s|^  expected_sites: .*|  expected_sites: [${expected//,/, }]|" \
  "$TOP/deploy/config/three-site-registrar.yaml" >"$WORK/registrar.yaml"
start registrar ip netns exec "$ns" "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN"
for s in "${sites[@]}"; do
  start "site$s" ip netns exec "$ns" "$BIN/radreg-site" --config "$WORK/site-$s.yaml" --domain "$DOMAIN"
done
wait_status 20 "s['sites'] == ${#sites[@]}" || fail "the sites did not announce themselves"
in_ns python3 - "$WORK/ast" "${sites[@]}" <<'PY' || fail "the ASTERIX sender failed"
import socket, sys, time
group, speed = "239.255.48.1", 20.0
out = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
out.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton("127.0.0.1"))
out.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
# Bad datagrams first, to the first site: a short block, a length beyond the datagram, an
# unknown category (CAT062, which radreg does not decode).
for bad in (b"\x30\x00", b"\x30\x00\x40\x80\x00", b"\x3e\x00\x05\x80\x01"):
    out.sendto(bad, (group, 8601))
def first_time(b):
    # The block's first record's time of day: after its FSPEC, I048/010 then I048/140, I034/010
    # and I034/000 then I034/030, I021/010 and I021/040 (2 octets) then I021/071.
    end = 3
    while b[end] & 1:
        end += 1
    at = end + 1 + {48: 2, 34: 3, 21: 4}[b[0]]
    return int.from_bytes(b[at:at + 3], "big") / 128
blocks = []
for sic, site in enumerate(sys.argv[2:], start=1):
    data = open(f"{sys.argv[1]}/{site}.ast", "rb").read()
    at = 0
    while at < len(data):
        n = (data[at + 1] << 8) | data[at + 2]
        blocks.append((first_time(data[at:at + n]), sic, data[at:at + n]))
        at += n
blocks.sort(key=lambda b: (b[0], b[1]))  # in time; a site's blocks in their file order
start = time.monotonic()
for t, sic, block in blocks:
    delay = start + (t - blocks[0][0]) / speed - time.monotonic()
    if delay > 0:
        time.sleep(delay)
    out.sendto(block, (group, 8600 + sic))
print(f"sent {len(blocks)} datagrams")
PY
# Every plot reaches the registrar (a 2d plot in the cone of silence is then refused there,
# as from any source: altitude_out_of_range).
wait_status 30 "s['received'] == $sent" || fail "not every plot of the UDP feeds was received ($sent sent)"
"$BIN/radreg-sim" --scenario "$scenario" --runs 2 --dump --no-figures --threads 1 \
  --out "$WORK/sim" >/dev/null 2>&1 || fail "radreg-sim failed"
ok=0
for _ in $(seq 10); do
  in_ns "$BIN/radreg-monitor" --domain "$DOMAIN" --once --json --timeout 10 >"$WORK/bias.json" || fail "no BiasEstimate"
  if python3 "$(dirname "$0")/near_unquantised.py" "$WORK/bias.json" "$WORK/sim" 0.25 "the UDP feeds"; then
    ok=1
    break
  fi
  sleep 1
done
[ "$ok" -eq 1 ] || fail "the estimate from the UDP feeds is not radreg-sim's within the quantisation"
# The same recording offline: the live estimate, bit for bit.
same_as_offline "$scenario"
for s in "${sites[@]}"; do
  pid=pid_site$s
  kill -TERM "${!pid}"
  wait "${!pid}" || fail "site $s did not stop cleanly: $(tail -3 "$WORK/site$s.log")"
  grep -o "ASTERIX .*" "$WORK/site$s.log" | tail -1
done
grep "ASTERIX" "$WORK/site${sites[0]}.log" | tail -1 |
  grep -q "1 short_block, 1 block_length_beyond_datagram, 1 unknown_category" ||
  fail "site ${sites[0]} did not count the malformed datagrams by reason"
echo "ok"
