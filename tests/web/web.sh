#!/usr/bin/env bash
# radreg-web with the demo topology (registrar, sites A and B of zhang2013 at 2x), in headless
# Chromium (page_test.mjs): no console error, both sites with /api/bias's values (and
# radreg-monitor's), each new estimate on the page within 2 s, "no data for N s" once the
# registrar stops; /metrics parses as Prometheus text and `promtool check metrics` finds
# nothing; bad requests (methods, parameters, sizes) get a clear status and a crowd of clients
# never stalls the DDS side. The screenshots are left in WORK.
#   web.sh BIN TOP WORK NODE_DIR   (NODE_DIR: where puppeteer-core is installed, once)
BIN=$1 TOP=$2 WORK=$3 NODE_DIR=$4
rm -rf "$WORK" && mkdir -p "$WORK"
source "$TOP/tests/integration/lib.sh"
source "$TOP/tests/web/lib.sh"
use_puppeteer "$NODE_DIR"
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
url=http://127.0.0.1:$port
cat >"$WORK/web.yaml" <<YAML
version: 1
web: {listen: "127.0.0.1:$port", no_data_after_s: 3, max_streams: 8}
YAML
start web "$BIN/radreg-web" --config "$WORK/web.yaml" --domain "$DOMAIN"
start_demo_topology
for _ in $(seq 1 50); do curl -sf "$url/api/overview" >/dev/null && break; sleep 0.2; done
curl -sf "$url/api/overview" >/dev/null || fail "radreg-web does not answer: $(tail -3 "$WORK/web.log")"

# The page, live.
node "$NODE_DIR/page_test.mjs" live "$url" "$WORK" >"$WORK/live.json" || fail "live page: $(cat "$WORK/live.json")"
python3 -c "import json; j = json.load(open('$WORK/live.json')); assert j['sites'] == ['A', 'B'], j" ||
  fail "the page does not show sites A and B"
echo "live: $(cat "$WORK/live.json")"

# Bad requests, while the registrar publishes.
code=$(curl -s -o "$WORK/nope.json" -w '%{http_code}' "$url/no/such/path")
[ "$code" = 404 ] && grep -q '"no such path"' "$WORK/nope.json" || fail "unknown path: $code $(cat "$WORK/nope.json")"
python3 -c "print('X-Huge: ' + 'a' * 100000)" >"$WORK/huge-header.txt"
code=$(curl -s -o /dev/null -w '%{http_code}' -H @"$WORK/huge-header.txt" "$url/api/bias")
[ "$code" = 400 ] || [ "$code" = 431 ] || fail "a 100 kB header got $code"
code=$(curl -s -o /dev/null -w '%{http_code}' "$url/api/bias?$(python3 -c "print('q=' + 'b' * 20000)")")
[ "$code" = 414 ] || [ "$code" = 400 ] || fail "a 20 kB URI got $code"
# Only GET and HEAD: any other method on a path served is 405 with Allow, on another path 404.
for method in POST PUT DELETE PATCH OPTIONS; do
  code=$(curl -s -D "$WORK/405.headers" -o "$WORK/405.json" -w '%{http_code}' -X "$method" -d 'x=1' "$url/api/bias")
  [ "$code" = 405 ] && grep -qi '^Allow: GET, HEAD' "$WORK/405.headers" ||
    fail "$method /api/bias got $code $(cat "$WORK/405.headers" "$WORK/405.json")"
done
for body in "" "-d x=1"; do
  code=$(curl -s -o /dev/null -w '%{http_code}' -X POST $body "$url/no/such/path")
  [ "$code" = 404 ] || fail "POST /no/such/path ${body:+with a body }got $code"
  code=$(curl -s -o /dev/null -w '%{http_code}' -X POST $body "$url/api/history")
  [ "$code" = 405 ] || fail "POST /api/history ${body:+with a body }got $code"
done
code=$(curl -s -o /dev/null -w '%{http_code}' -I "$url/api/bias")
[ "$code" = 200 ] || fail "HEAD /api/bias got $code"
# Every parameter checked: what the path does not take, a site nobody reported, a bad number.
refused() {  # refused QUERY TEXT: 400 whose error names TEXT
  local code
  code=$(curl -s -o "$WORK/400.json" -w '%{http_code}' "$url$1")
  [ "$code" = 400 ] && grep -qF "$2" "$WORK/400.json" || fail "$1 got $code $(cat "$WORK/400.json"), not 400 naming $2"
}
refused "/api/history?site=nonexistent" "no site 'nonexistent'"
refused "/api/history?site=%zz" "no site '%zz'"
refused "/api/history?limit=abc" "'limit' is 'abc'"
refused "/api/history?limit=0" "'limit' is '0'"
refused "/api/history?sites=A" "no parameter 'sites'"
refused "/api/bias?x=1" "/api/bias takes no parameter 'x'"
refused "/metrics?format=json" "no parameter 'format'"
curl -sf "$url/api/history?site=A&limit=3" >"$WORK/history-a.json" || fail "/api/history?site=A&limit=3"
python3 - "$WORK/history-a.json" <<'PY' || fail "/api/history?site=A&limit=3: $(cat "$WORK/history-a.json")"
import json, sys
e = json.load(open(sys.argv[1]))["estimates"]
assert len(e) == 3, f"{len(e)} estimates, asked for 3"
assert all([s["site_id"] for s in x["sites"]] == ["A"] for x in e), "another site's entries"
assert e[0]["epoch_index"] < e[1]["epoch_index"] < e[2]["epoch_index"], "not the newest, oldest first"
print(f"/api/history?site=A&limit=3: epochs {[x['epoch_index'] for x in e]}, site A only")
PY
python3 "$TOP/tests/web/flood.py" 127.0.0.1 "$port" 200 12 >"$WORK/flood.json" ||
  fail "flood: $(cat "$WORK/flood.json")"
echo "flood: $(cat "$WORK/flood.json")"

wait_demo_topology
node "$NODE_DIR/page_test.mjs" final "$url" "$WORK" >"$WORK/final.json" || fail "final page: $(cat "$WORK/final.json")"
curl -sf "$url/api/bias" >"$WORK/api-bias.json" || fail "no /api/bias"
"$BIN/radreg-monitor" --domain "$DOMAIN" --once --json --timeout 10 >"$WORK/monitor.json" || fail "no BiasEstimate from the monitor"
python3 - "$WORK/api-bias.json" "$WORK/monitor.json" <<'PY' || fail "/api/bias and radreg-monitor --once --json differ"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
# The same estimate; the registrar republishes it every bias_period_s, so the publication
# count and time may be the next one's.
same = {k for k in a if k not in ("publication", "published_ns")}
assert set(a) == set(b), (set(a) ^ set(b))
diff = {k: (a[k], b[k]) for k in same if a[k] != b[k]}
assert not diff, diff
print(f"/api/bias equals radreg-monitor --once --json ({len(same)} fields, epoch {a['epoch_index']})")
PY
echo "final: $(cat "$WORK/final.json")"
curl -sf "$url/api/targets" >"$WORK/targets.json" || fail "no /api/targets"
python3 - "$WORK/targets.json" <<'PY' || fail "/api/targets"
import json, sys
t = json.load(open(sys.argv[1]))
# zhang2013's 4 targets fly within ~150 km of site A (68.92 N, 137.25 W).
assert len(t) == 4, f"{len(t)} targets on the map, the scenario has 4"
for x in t:
    assert 67 < x["lat_deg"] < 71 and -142 < x["lon_deg"] < -132, x
    assert x["used"], f"target {x['target_id']} not marked as used"
print(f"/api/targets: {len(t)} targets placed where the scenario flies them, all used")
PY
curl -sf "$url/metrics" >"$WORK/metrics.txt" || fail "no /metrics"
python3 "$TOP/tests/web/metrics_check.py" "$WORK/metrics.txt" A B || fail "/metrics"
promtool=$(command -v promtool || true)
if [ -z "$promtool" ]; then  # Debian's, unpacked into the build tree: no service installed
  promtool=$NODE_DIR/promtool/usr/bin/promtool
  if [ ! -x "$promtool" ]; then
    (mkdir -p "$NODE_DIR/promtool" && cd "$NODE_DIR/promtool" && apt-get download prometheus >&2 &&
      dpkg-deb -x prometheus_*.deb . && rm -f prometheus_*.deb) || fail "cannot unpack Debian's promtool (apt-get download prometheus)"
  fi
fi
"$promtool" check metrics <"$WORK/metrics.txt" >"$WORK/promtool.txt" 2>&1 ||
  fail "promtool check metrics: $(cat "$WORK/promtool.txt")"
echo "promtool check metrics: clean"

# The registrar stops: the page says for how long there has been no data.
kill -TERM "$pid_registrar"
wait "$pid_registrar" || fail "the registrar did not stop cleanly"
node "$NODE_DIR/page_test.mjs" nodata "$url" "$WORK" >"$WORK/nodata.json" || fail "no-data page: $(cat "$WORK/nodata.json")"
echo "nodata: $(cat "$WORK/nodata.json")"
kill -TERM "$pid_web"
wait "$pid_web" || fail "radreg-web did not stop cleanly"
echo "ok (screenshots: $WORK/radreg-web.png, $WORK/radreg-web-nodata.png)"
