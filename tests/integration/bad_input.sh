#!/usr/bin/env bash
# Bad plots among good ones (NaN, inf, negative range, angles out of range, an unknown site,
# duplicate and stale sequences, a jump in time): the estimate equals the clean run's and the
# status counts match what was sent, reason by reason.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
start registrar "$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN"
"$BIN/radreg-test-publisher" --domain "$DOMAIN" --scenario "$TOP/deploy/scenarios/zhang2013.yaml" \
  --run 4 --every 37 --out "$WORK/sent.json" || fail "publisher failed"
cat "$WORK/sent.json"
wait_status 20 "s['accepted'] == 800 and s['received'] == 800 + json.load(open('$WORK/sent.json'))['bad'] and s['pairs'] == 400" ||
  fail "counts do not add up"
python3 - "$WORK/status.json" "$WORK/sent.json" <<'PY'
import json, sys
status, sent = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
for reason, count in status["rejected"].items():
    assert count == sent["rejected"].get(reason, 0), (reason, count, sent["rejected"].get(reason, 0))
print("rejections match, reason by reason:", status["rejected"])
PY
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 4 relinearized
echo "ok"
