#!/usr/bin/env bash
# Sites first: they publish everything before a registrar exists; the registrar, started
# later, still gets every plot from the sites' transient-local history. radreg-web runs from the
# start: its map reads the plots best-effort and acknowledges nothing, so a site that waited
# for any reader would count its plots delivered to it and end before the registrar came. Then
# a monitor that joins late gets the last estimate from the bias topic's history, every time in
# 20 tries.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
printf 'version: 1\nweb: {listen: "127.0.0.1:%s"}\n' "$port" >"$WORK/web.yaml"
start web "$BIN/radreg-web" --config "$WORK/web.yaml" --domain "$DOMAIN"
start a "$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed max --run 1
start b "$BIN/radreg-site" --config "$TOP/deploy/config/site-b.yaml" --domain "$DOMAIN" --speed max --run 1
# The map has both sites (so it matched their writers) before the registrar starts.
for i in $(seq 1 100); do
  curl -sf "http://127.0.0.1:$port/api/overview" 2>/dev/null |
    python3 -c 'import json, sys; assert len(json.load(sys.stdin)["sites"]) == 2' 2>/dev/null && break
  [ "$i" -lt 100 ] || fail "radreg-web did not see both sites in 20 s"
  sleep 0.2
done
sleep 1
grep -q "source ended, 400 plots published" "$WORK/a.log" || fail "site A did not publish first: $(cat "$WORK/a.log")"
grep -q "source ended, 400 plots published" "$WORK/b.log" || fail "site B did not publish first"
kill -0 "$pid_a" 2>/dev/null && kill -0 "$pid_b" 2>/dev/null ||
  fail "a site ended before any registrar subscribed: $(cat "$WORK/a.log" "$WORK/b.log")"
start registrar "$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN"
wait "$pid_a" || fail "site A: $(cat "$WORK/a.log")"
wait "$pid_b" || fail "site B: $(cat "$WORK/b.log")"
wait_status 20 "s['received'] == 800 and s['accepted'] == 800 and s['pairs'] == 400" ||
  fail "registrar started last did not get every plot"
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 1 relinearized
# The sites are gone; the registrar has published. Late monitors, 20 times.
for i in $(seq 1 20); do
  "$BIN/radreg-monitor" --domain "$DOMAIN" --once --json --timeout 5 >"$WORK/late-$i.json" ||
    fail "late monitor $i got no estimate"
  python3 -c "import json; j=json.load(open('$WORK/late-$i.json')); assert j['pairs_used'] == 400, j['pairs_used']" ||
    fail "late monitor $i got an old estimate"
done
echo "20/20 late monitors got the last estimate"
echo "ok"
