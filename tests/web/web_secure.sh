#!/usr/bin/env bash
# radreg-web over HTTPS with tokens (web.tls, web.auth), with the demo topology of web.sh: a
# certificate made here for 127.0.0.1 (curl verifies it; Chromium trusts that one key only),
# a tokens file of two. Checked: a token as Bearer and as HTTP Basic's password is served; no
# token gets 401 with a Basic challenge, a wrong one 403, both without detail and counted in
# /metrics; /healthz is public; a plain-HTTP request to the HTTPS port gets no answer (a token
# never travels in clear); the page in headless Chromium, live and final, over https with the
# token; radreg-web warns when it listens beyond loopback without TLS and auth.
#   web_secure.sh BIN TOP WORK NODE_DIR   (NODE_DIR: where web.sh installed puppeteer-core)
BIN=$1 TOP=$2 WORK=$3 NODE_DIR=$4
rm -rf "$WORK" && mkdir -p "$WORK"
source "$TOP/tests/integration/lib.sh"
source "$TOP/tests/web/lib.sh"
use_puppeteer "$NODE_DIR"

openssl req -x509 -newkey ec -pkeyopt ec_paramgen_curve:prime256v1 -nodes -days 2 \
  -subj "/CN=radreg-web test" -addext "subjectAltName=IP:127.0.0.1" \
  -keyout "$WORK/web.key" -out "$WORK/web.pem" >"$WORK/openssl.log" 2>&1 || fail "openssl: $(cat "$WORK/openssl.log")"
spki=$(openssl x509 -in "$WORK/web.pem" -pubkey -noout | openssl pkey -pubin -outform der |
  openssl dgst -sha256 -binary | base64)
token=$(openssl rand -hex 24)
printf '# the test display\n%s\n%s\n' "$token" "$(openssl rand -hex 24)" >"$WORK/tokens.txt"
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
url=https://127.0.0.1:$port
cat >"$WORK/web.yaml" <<YAML
version: 1
web:
  listen: "127.0.0.1:$port"
  no_data_after_s: 3
  max_streams: 8
  tls: {certificate: web.pem, key: web.key}
  auth: {tokens_file: tokens.txt}
YAML
start web "$BIN/radreg-web" --config "$WORK/web.yaml" --domain "$DOMAIN"
start_demo_topology
get() {  # get PATH [CURL ARGS...]: prints the HTTP status
  local path=$1; shift
  curl -s --cacert "$WORK/web.pem" -o "$WORK/body" -D "$WORK/headers" -w '%{http_code}' "$@" "$url$path"
}
for _ in $(seq 1 50); do [ "$(get /healthz)" = 200 ] && break; sleep 0.2; done
[ "$(get /healthz)" = 200 ] || fail "https /healthz: $(tail -3 "$WORK/web.log")"
grep -q "https://127.0.0.1:$port/" "$WORK/web.log" && grep -q "web.auth: 2 token(s)" "$WORK/web.log" ||
  fail "radreg-web's log does not say https and tokens: $(cat "$WORK/web.log")"

for path in / /api/overview /api/history /metrics /app.js /no/such/path; do
  code=$(get "$path")
  [ "$code" = 401 ] && grep -qi '^WWW-Authenticate: Basic realm="radreg"' "$WORK/headers" ||
    fail "$path without a token got $code"
  grep -q '"unauthorized"' "$WORK/body" && ! grep -qi "token\|tokens.txt\|bias" "$WORK/body" ||
    fail "$path: the refusal says more than unauthorized: $(cat "$WORK/body")"
  code=$(get "$path" -H "Authorization: Bearer not-$token")
  [ "$code" = 403 ] && grep -q '"forbidden"' "$WORK/body" || fail "$path with a wrong token got $code"
done
code=$(get /api/overview -u "anyone:wrong")
[ "$code" = 403 ] || fail "Basic with a wrong password got $code"
code=$(get /api/overview -X POST -d x=1)
[ "$code" = 401 ] || fail "POST without a token got $code (credentials come before the method)"
[ "$(get /api/overview -H "Authorization: Bearer $token")" = 200 ] || fail "Bearer token refused"
[ "$(get /api/overview -u "prometheus:$token")" = 200 ] || fail "Basic with the token as password refused"
[ "$(get /no/such/path -H "Authorization: Bearer $token")" = 404 ] || fail "an unknown path with a token is not 404"
# Plain HTTP to the HTTPS port: no HTTP answer at all, so a token sent so goes nowhere.
code=$(curl -s -o /dev/null -w '%{http_code}' -H "Authorization: Bearer $token" "http://127.0.0.1:$port/api/bias" || true)
[ "$code" = 000 ] || fail "plain HTTP to the HTTPS port got HTTP $code"
# A client that does not know the certificate refuses the server.
curl -s -o /dev/null "$url/healthz" && fail "curl without the certificate trusted it"
echo "refusals: 401 without a token, 403 with a wrong one (6 paths each), Basic and Bearer served, plain HTTP unanswered"

RADREG_TOKEN=$token RADREG_CERT_SPKI=$spki NODE_EXTRA_CA_CERTS=$WORK/web.pem \
  node "$NODE_DIR/page_test.mjs" live "$url" "$WORK" >"$WORK/live.json" || fail "live page over https: $(cat "$WORK/live.json")"
python3 -c "import json; j = json.load(open('$WORK/live.json')); assert j['sites'] == ['A', 'B'], j" ||
  fail "the page over https does not show sites A and B"
echo "live over https: $(cat "$WORK/live.json")"
wait_demo_topology
RADREG_TOKEN=$token RADREG_CERT_SPKI=$spki NODE_EXTRA_CA_CERTS=$WORK/web.pem \
  node "$NODE_DIR/page_test.mjs" final "$url" "$WORK" >"$WORK/final.json" || fail "final page over https: $(cat "$WORK/final.json")"
echo "final over https: $(cat "$WORK/final.json")"
get /metrics -H "Authorization: Bearer $token" >/dev/null
python3 - "$WORK/body" <<'PY' || fail "/metrics does not count the refusals: $(grep refused "$WORK/body")"
import re, sys
text = open(sys.argv[1]).read()
counts = dict(re.findall(r'^radreg_web_requests_refused_total\{reason="(\w+)"\} (\d+)$', text, re.M))
assert int(counts["no_credentials"]) >= 7 and int(counts["bad_credentials"]) >= 7, counts
print("refused in /metrics:", counts)
PY
kill -TERM "$pid_web"
wait "$pid_web" || fail "radreg-web did not stop cleanly"

# Beyond loopback without TLS and auth: served, with a warning naming what is missing.
printf 'version: 1\nweb: {listen: "0.0.0.0:%s"}\n' "$port" >"$WORK/open.yaml"
start open "$BIN/radreg-web" --config "$WORK/open.yaml" --domain "$DOMAIN"
for _ in $(seq 1 50); do curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && break; sleep 0.2; done
grep -q "warn.*without TLS and authentication" "$WORK/open.log" || fail "no warning: $(cat "$WORK/open.log")"
kill -TERM "$pid_open"
wait "$pid_open" || fail "radreg-web (open) did not stop cleanly"
echo "ok"
