#!/usr/bin/env bash
# Whole-message protection at full speed (docs/security.md): a registrar and the paper's sites A
# and B at --speed max with a PKI of make-pki.sh --rtps-protection KIND, RUNS times, and how
# many runs had a process fail (Fast DDS 2.9.1's add_statistics_submessage abort is exit 134).
# RADREG_DDS_TRANSPORT=udp for UDP alone (the abort needs it; shared memory did not show it).
#   protected_messages.sh BIN_DIR SOURCE_DIR WORK KIND RUNS DOMAIN
set -uo pipefail
BIN=$1 TOP=$2 WORK=$3 KIND=$4 RUNS=$5 DOMAIN=$6
rm -rf "$WORK" && mkdir -p "$WORK"
pki=$WORK/pki
"$TOP/deploy/security/make-pki.sh" --rtps-protection "$KIND" --domains "$DOMAIN-$DOMAIN" "$pki" \
  registrar:registrar site:A site:B >/dev/null || exit 2
fail() { echo "FAIL: $*" >&2; exit 2; }
source "$TOP/tests/security/lib.sh"
plain_topology_configs "$WORK" 20
with_security "$WORK/plain-registrar.yaml" "$WORK/registrar.yaml" registrar "$pki"
with_security "$WORK/plain-a.yaml" "$WORK/a.yaml" A "$pki"
with_security "$WORK/plain-b.yaml" "$WORK/b.yaml" B "$pki"
failed=0
for r in $(seq 1 "$RUNS"); do
  "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN" >"$WORK/registrar-$r.log" 2>&1 &
  registrar=$!
  "$BIN/radreg-site" --config "$WORK/a.yaml" --domain "$DOMAIN" --speed max --run 1 >"$WORK/a-$r.log" 2>&1 &
  a=$!
  "$BIN/radreg-site" --config "$WORK/b.yaml" --domain "$DOMAIN" --speed max --run 1 >"$WORK/b-$r.log" 2>&1 &
  b=$!
  wait "$a"; ea=$?
  wait "$b"; eb=$?
  sleep 2
  kill -TERM "$registrar"; wait "$registrar"; er=$?
  taken=$(grep -o '[0-9]* accepted' "$WORK/registrar-$r.log" | tail -1)
  echo "run $r: site A exit $ea, site B exit $eb, registrar exit $er; ${taken:-no count} of 800 plots"
  [ "$ea" -eq 0 ] && [ "$eb" -eq 0 ] && [ "$er" -eq 0 ] || failed=$((failed + 1))
done
echo "rtps_protection_kind $KIND: $failed of $RUNS runs with a failed process"
