#!/usr/bin/env bash
# DDS-Security end to end (label security). Everything runs in a network namespace of its own,
# over UDP on its loopback, so that a capture there holds every byte the processes exchanged.
# With the PKI of deploy/security/make-pki.sh:
#  - strangers are refused and none of their plots is taken: a site without identity, a site
#    whose PKI is its own (the registrar logs why), a revoked identity that does not know it
#    (the registrar's revocation list does); an expired certificate, one signed by another CA
#    and a revoked one are refused before they start, the file and the reason named;
#  - permissions hold: a display identity cannot publish plots, a site identity cannot publish
#    radreg/bias;
#  - the secure topology gives the estimate of the plain one, bit for bit, and radreg-sim's;
#  - on the wire: the plots' and the estimate's values, the registrar's id and the topic names
#    are in the plain run's capture (so the search can fail) and not in the secure run's.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$TOP/tests/integration/lib.sh"
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null || ! command -v dumpcap >/dev/null ||
   ! command -v openssl >/dev/null; then
  echo "SKIP: needs root, iproute2, dumpcap (tshark) and openssl"
  exit 77
fi
ns=rr-sec-$DOMAIN
capture_pid=
teardown() {
  [ -z "$capture_pid" ] || kill -INT "$capture_pid" 2>/dev/null || true
  cleanup
  ip netns del "$ns" 2>/dev/null || true
}
trap teardown EXIT
ip netns add "$ns"
ip -n "$ns" link set lo up
ip -n "$ns" link set lo multicast on
ip -n "$ns" route add 224.0.0.0/4 dev lo
export RADREG_DDS_TRANSPORT=udp
in_ns="ip netns exec $ns"
RUN_MONITOR=$in_ns
run=3

pki=$WORK/pki
"$TOP/deploy/security/make-pki.sh" "$pki" registrar:registrar site:A site:B display:display >/dev/null
"$TOP/deploy/security/make-pki.sh" --not-before 20240101000000Z --not-after 20240201000000Z \
  "$pki" site:expired >/dev/null
"$TOP/deploy/security/make-pki.sh" "$pki" site:revoked >/dev/null
"$TOP/deploy/security/make-pki.sh" --revoke revoked "$pki" >/dev/null
"$TOP/deploy/security/make-pki.sh" "$WORK/rogue" site:A >/dev/null  # a stranger's own PKI

source "$TOP/tests/security/lib.sh"
plain_topology_configs "$WORK" 5
with_security "$WORK/plain-registrar.yaml" "$WORK/registrar.yaml" registrar "$pki"
with_security "$WORK/plain-a.yaml" "$WORK/site-a.yaml" A "$pki"
with_security "$WORK/plain-b.yaml" "$WORK/site-b.yaml" B "$pki"
printf 'dds:\n  domain: 0\n' >"$WORK/plain-display.yaml"
with_security "$WORK/plain-display.yaml" "$WORK/display.yaml" display "$pki"
with_security "$WORK/plain-a.yaml" "$WORK/rogue-a.yaml" A "$WORK/rogue"
with_security "$WORK/plain-a.yaml" "$WORK/display-as-site.yaml" display "$pki"
with_security "$WORK/plain-a.yaml" "$WORK/expired-a.yaml" expired "$pki"
with_security "$WORK/plain-a.yaml" "$WORK/revoked-a.yaml" revoked "$pki"
# The revoked identity where nobody gave it the revocation list.
sed 's|, identity_crl: [^}]*}|}|' "$WORK/revoked-a.yaml" >"$WORK/revoked-no-crl-a.yaml"
grep -q "^  security: .*identity_crl" "$WORK/revoked-no-crl-a.yaml" && fail "could not derive revoked-no-crl-a.yaml"
# A's certificate from the stranger's CA, everything else ours.
sed "s|certificate: $pki/A/cert.pem|certificate: $WORK/rogue/A/cert.pem|" "$WORK/site-a.yaml" >"$WORK/wrong-ca-a.yaml"
MONITOR_OPTS="--config $WORK/display.yaml"

# expect_refusal NAME EXIT_CODE PATTERN CMD...: CMD exits EXIT_CODE and its log says PATTERN.
expect_refusal() {
  local name=$1 code=$2 pattern=$3 rc=0
  shift 3
  $in_ns "$@" >"$WORK/$name.log" 2>&1 || rc=$?
  [ "$rc" -eq "$code" ] || fail "$name: exit $rc, not $code: $(tail -3 "$WORK/$name.log")"
  grep -E "$pattern" "$WORK/$name.log" | head -1 | sed "s|^|$name: |" ||
    fail "$name: no line saying /$pattern/ in its log: $(tail -3 "$WORK/$name.log")"
}

capture() {  # capture FILE: every packet on the namespace's loopback, until stop_capture
  $in_ns dumpcap -q -i lo -w "$1" 2>"$WORK/dumpcap.log" &
  capture_pid=$!
  for _ in $(seq 50); do grep -q "Capturing on" "$WORK/dumpcap.log" && return 0; sleep 0.1; done
  fail "dumpcap did not start: $(cat "$WORK/dumpcap.log")"
}
stop_capture() {
  kill -INT "$capture_pid"
  wait "$capture_pid" 2>/dev/null || true
  capture_pid=
}

# Both sites of run $run at full speed; the estimate ends in $WORK/bias-NAME.json.
topology() {  # topology NAME REGISTRAR_CFG SITE_A_CFG SITE_B_CFG
  local name=$1
  start "registrar_$name" $in_ns "$BIN/radreg-registrar" --config "$2" --domain "$DOMAIN"
  eval "registrar_pid=\$pid_registrar_$name"
  wait_status 30 "s['received'] == 0" || fail "$name: the registrar's status never came"
  if [ "$name" = secure ]; then strangers; fi
  # The wire from here on: what the topology itself exchanges (a stranger without security
  # talks in clear, and would be in it).
  capture "$WORK/$name.pcap"
  $in_ns "$BIN/radreg-site" --config "$3" --domain "$DOMAIN" --speed max --run $run >"$WORK/$name-a.log" 2>&1 &
  local a=$!
  # Site B in batches (radreg/plot_batches), which the permissions must allow as well.
  $in_ns "$BIN/radreg-site" --config "$4" --domain "$DOMAIN" --speed max --run $run --batch 16 >"$WORK/$name-b.log" 2>&1 ||
    fail "$name: site B: $(tail -3 "$WORK/$name-b.log")"
  wait $a || fail "$name: site A: $(tail -3 "$WORK/$name-a.log")"
  wait_status 30 "s['received'] == 800 and s['accepted'] == 800 and s['pairs'] == 400" ||
    fail "$name: not every plot was accepted, or others came"
  compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" $run relinearized
  cp "$WORK/bias.json" "$WORK/bias-$name.json"
  kill -TERM "$registrar_pid"
  wait "$registrar_pid" 2>/dev/null || true
  stop_capture
}

# Strangers and wrong permissions, against the secure registrar before the sites come.
strangers() {
  expect_refusal no-identity 1 "no registrar subscribed" \
    "$BIN/radreg-site" --config "$WORK/plain-a.yaml" --domain "$DOMAIN" --speed max --run $run
  expect_refusal own-pki 1 "no registrar subscribed" \
    "$BIN/radreg-site" --config "$WORK/rogue-a.yaml" --domain "$DOMAIN" --speed max --run $run
  expect_refusal revoked-unaware 1 "no registrar subscribed" \
    "$BIN/radreg-site" --config "$WORK/revoked-no-crl-a.yaml" --domain "$DOMAIN" --speed max --run $run
  expect_refusal display-publishes-plots 1 "radreg/(sites|plots) topic not found in allow rule" \
    "$BIN/radreg-site" --config "$WORK/display-as-site.yaml" --domain "$DOMAIN" --speed max --run $run
  expect_refusal site-publishes-bias 1 "cannot create a writer for radreg/bias" \
    "$BIN/radreg-test-publisher" --config "$WORK/site-a.yaml" --domain "$DOMAIN" \
    --scenario "$TOP/deploy/scenarios/zhang2013.yaml" --forge-bias 5
  expect_refusal expired 3 "dds.security.certificate: certificate .* expired on 2024-02-01T00:00:00Z" \
    "$BIN/radreg-site" --config "$WORK/expired-a.yaml" --domain "$DOMAIN"
  expect_refusal revoked 3 "dds.security.certificate: certificate .* is revoked" \
    "$BIN/radreg-site" --config "$WORK/revoked-a.yaml" --domain "$DOMAIN"
  expect_refusal wrong-ca 3 "dds.security.certificate: .* is not signed by the identity CA" \
    "$BIN/radreg-site" --config "$WORK/wrong-ca-a.yaml" --domain "$DOMAIN"
  wait_status 10 "s['received'] == 0" || fail "plots of strangers reached the registrar"
  local log=$WORK/registrar_secure.log
  grep -m1 "refused: it did not authenticate" "$log" || fail "the registrar did not log the strangers"
  # The side that receives the other's certificate first says why: which one depends on
  # who began the handshake.
  grep -m1 -H "unable to get local issuer certificate" "$log" "$WORK/own-pki.log" ||
    fail "neither the registrar nor the stranger said why the certificate was refused"
  grep -m1 "certificate revoked" "$log" || fail "the registrar did not refuse the revoked identity"
  echo "strangers: 0 plots received from them"
}

topology secure "$WORK/registrar.yaml" "$WORK/site-a.yaml" "$WORK/site-b.yaml"
MONITOR_OPTS=
topology plain "$TOP/tests/fixtures/registrar-relinearized.yaml" "$WORK/plain-a.yaml" "$WORK/plain-b.yaml"

# An estimate without what differs between any two publications of it.
estimate_of() {
  python3 -c "import json,sys; b=json.load(open(sys.argv[1])); [b.pop(k) for k in ('publication','published_ns')]; print(json.dumps(b, sort_keys=True))" "$1"
}
cmp -s <(estimate_of "$WORK/bias-secure.json") <(estimate_of "$WORK/bias-plain.json") ||
  fail "the secure estimate differs from the plain one: $(diff "$WORK/bias-secure.json" "$WORK/bias-plain.json")"
echo "secure estimate = plain estimate, bit for bit"

# What a listener must not read: plot ranges (little-endian doubles, as CDR writes them on x86),
# the estimate's values, the estimator's name (in every estimate and status) and the topic
# names. Not searched: participant names such as "radreg-registrar test-registrar", which the
# participant announcements carry in clear (DDS-Security authenticates with them; the
# registrar's and the sites' ids are no secret). Each participant's permissions document is
# sent in clear too, in the authentication handshake (DDS-Security's c.perm), and it names the
# topics it may use: the topic names are searched outside those documents.
python3 - "$WORK/secure.pcap" "$WORK/plain.pcap" "$WORK/sim/plots.csv" "$WORK/bias-plain.json" "$run" <<'PY'
import csv, json, re, struct, sys
secure, plain = (open(p, "rb").read() for p in sys.argv[1:3])
documents = len(re.findall(rb"<permissions>", secure))
secure = re.sub(rb"<\?xml.*?</dds>", b"", secure, flags=re.S)
plots = [r for r in csv.DictReader(open(sys.argv[3])) if r["run"] == sys.argv[5]]
bias = json.load(open(sys.argv[4]))
needles = {f"plot range {r['site']}/{r['target']}/{r['k']}": struct.pack("<d", float(r["range_m"]))
           for r in plots[::20]}
for s in bias["sites"]:
    for c in ("range_m", "azimuth_rad", "elevation_rad"):
        needles[f"bias {s['site_id']} {c}"] = struct.pack("<d", s[c])
needles["estimator name"] = bias["estimator"].encode()
for t in ("radreg/plots", "radreg/bias", "radreg/sites"):
    needles[t] = t.encode()
assert secure.count(b"RTPS") > 100, f"the secure capture holds only {secure.count(b'RTPS')} RTPS messages"
in_plain = [n for n, v in needles.items() if v in plain]
in_secure = [n for n, v in needles.items() if v in secure]
print(f"capture: {len(secure)} bytes, {secure.count(b'RTPS')} RTPS messages secure (less "
      f"{documents} permissions documents of the handshakes); "
      f"{len(plain)} bytes plain. Of {len(needles)} values, {len(in_plain)} are readable in the "
      f"plain capture and {len(in_secure)} in the secure one")
assert len(in_plain) == len(needles), f"the plain capture lacks {set(needles) - set(in_plain)}"
assert not in_secure, f"readable on the secure wire: {in_secure}"
PY
# Wireshark's RTPS dissector sees secure submessages, and no plain user data, in the secure run.
if command -v tshark >/dev/null; then
  sec=$(tshark -r "$WORK/secure.pcap" -Y 'rtps.sm.id == 0x30' 2>/dev/null | wc -l)
  echo "tshark: $sec packets with SEC_BODY submessages in the secure capture"
  [ "$sec" -gt 0 ] || fail "tshark finds no SEC_BODY submessage in the secure capture"
fi
echo "ok"
