#!/usr/bin/env bash
# Live ASTERIX over UDP multicast, in a network namespace of the test's own (multicast on its
# loopback only): the three-site scenario's run 1 as CAT034/CAT048 datagrams sent scan by scan
# at 20x real time to one group and port per radar; three radreg-site processes (source:
# asterix, udp, the group joined on 127.0.0.1) publish them as they come. Malformed datagrams
# sent to site A first (a short block, a length beyond the datagram, an unknown category) are
# counted by reason and change nothing. Every plot reaches the registrar and the estimate is
# the unquantised one within 0.25 sd, as for a recording (integration.asterix_replay).
BIN=$1 TOP=$2 WORK=$3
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
scenario=$TOP/deploy/scenarios/three-site.yaml
export_asterix "$scenario"
sic=0
for s in A B C; do
  sic=$((sic + 1))
  asterix_site_yaml "$WORK/site-$s.yaml" "$s" "$scenario" \
    "udp: \"239.255.48.1:$((8600 + sic))\", interface: 127.0.0.1, sac: 0, sic: $sic"
done
start registrar ip netns exec "$ns" "$BIN/radreg-registrar" --config "$TOP/deploy/config/three-site-registrar.yaml" --domain "$DOMAIN"
for s in A B C; do
  start "site$s" ip netns exec "$ns" "$BIN/radreg-site" --config "$WORK/site-$s.yaml" --domain "$DOMAIN"
done
wait_status 20 "s['sites'] == 3" || fail "the sites did not announce themselves"
in_ns python3 - "$WORK/ast" <<'PY' || fail "the ASTERIX sender failed"
import socket, sys, time
group, speed = "239.255.48.1", 20.0
out = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
out.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_IF, socket.inet_aton("127.0.0.1"))
out.setsockopt(socket.IPPROTO_IP, socket.IP_MULTICAST_LOOP, 1)
# Bad datagrams first, to site A: a short block, a length beyond the datagram, an unknown
# category (CAT062, which radreg does not decode).
for bad in (b"\x30\x00", b"\x30\x00\x40\x80\x00", b"\x3e\x00\x05\x80\x01"):
    out.sendto(bad, (group, 8601))
blocks = []
for sic, site in enumerate("ABC", start=1):
    data = open(f"{sys.argv[1]}/{site}.ast", "rb").read()
    at, scan = 0, 0
    while at < len(data):
        n = (data[at + 1] << 8) | data[at + 2]
        if data[at] == 34:
            scan += 1  # a north marker block starts the scan
        blocks.append((scan, sic, data[at:at + n]))
        at += n
blocks.sort(key=lambda b: b[0])  # every radar's scan k, then k + 1, ...
last = 0
for scan, sic, block in blocks:
    if scan != last:
        time.sleep(1.0 / speed)  # the scenario's scans are 1 s apart
        last = scan
    out.sendto(block, (group, 8600 + sic))
print(f"sent {len(blocks)} datagrams")
PY
wait_status 30 "s['accepted'] == 2020" || fail "not every plot of the UDP feeds was accepted"
"$BIN/radreg-sim" --scenario "$scenario" --runs 2 --dump --no-figures --threads 1 \
  --out "$WORK/sim" >/dev/null 2>&1 || fail "radreg-sim failed"
ok=0
for _ in $(seq 10); do
  in_ns "$BIN/radreg-monitor" --domain "$DOMAIN" --once --json --timeout 10 >"$WORK/bias.json" || fail "no BiasEstimate"
  if python3 - "$WORK/bias.json" "$WORK/sim/estimates.csv" <<'PY'
import csv, json, sys
bias = json.load(open(sys.argv[1]))
rows = [r for r in csv.DictReader(open(sys.argv[2])) if r["run"] == "1" and r["estimate"] == "fused"]
last = max(int(r["k"]) for r in rows)
if bias["epoch_index"] < last - 1:
    sys.exit(3)
sim = {(r["site"], r["component"]): (float(r["value"]), float(r["sd"])) for r in rows if int(r["k"]) == last}
worst = max(abs(s[c] - sim[(s["site_id"], c)][0]) / sim[(s["site_id"], c)][1]
            for s in bias["sites"] for c in ("range_m", "azimuth_rad", "elevation_rad"))
assert worst <= 0.25, worst
print(f"estimate from the UDP feeds equals the unquantised one within {worst:.3f} sd (limit 0.25)")
PY
  then ok=1; break; fi
  sleep 1
done
[ "$ok" -eq 1 ] || fail "the estimate from the UDP feeds is not radreg-sim's within the quantisation"
for s in A B C; do
  pid=pid_site$s
  kill -TERM "${!pid}"
  wait "${!pid}" || fail "site $s did not stop cleanly: $(tail -3 "$WORK/site$s.log")"
  grep -o "ASTERIX .*" "$WORK/site$s.log" | tail -1
done
grep "ASTERIX" "$WORK/siteA.log" | tail -1 |
  grep -q "1 short_block, 1 block_length_beyond_datagram, 1 unknown_category" ||
  fail "site A did not count the malformed datagrams by reason"
echo "ok"
