#!/usr/bin/env bash
# Moving biases live: the three sites of deploy/scenarios/drift.yaml (random walk, and site B's
# range 200 m up at 30 s), a registrar with the scenario's process noise and change detection.
# The change is located live as offline: on radreg/status (recent_bias_changes: site, epoch,
# onset), in the log and in radreg-monitor's table, the same as radreg-sim's changes.csv for the
# same plots (the Monte Carlo's run and radreg-sim --replay of its plots.csv); and the live
# estimate equals radreg-sim's. With NODE_DIR (test web.changes), the page in headless Chromium
# marks the change on site B's charts too (tests/web/page_test.mjs changes).
#   drift.sh BIN TOP WORK [NODE_DIR]
BIN=$1 TOP=$2 WORK=$3 NODE_DIR=${4:-}
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
cfg=$TOP/deploy/config
scenario=$TOP/deploy/scenarios/drift.yaml
# three-site-registrar.yaml with drift.yaml's engine: its process noise, change detection on.
python3 - "$cfg/three-site-registrar.yaml" "$WORK/registrar.yaml" <<'PY'
import re, sys
lines = open(sys.argv[1]).read().split("\n")
def set_value(block, key, value):
    i = lines.index(next(l for l in lines if l.startswith(f"  {block}:")))
    for j in range(i + 1, len(lines)):
        m = re.match(rf"^(    {key}: )(\S+)(.*)$", lines[j])
        if m:
            lines[j] = m.group(1) + value + m.group(3)
            return
        assert lines[j].startswith("    ") or not lines[j].strip(), f"{block}.{key} not found"
    raise SystemExit(f"{block}.{key} not found")
set_value("process_noise", "range_m", "0.5")
set_value("process_noise", "azimuth_rad", "5.0e-6")
set_value("process_noise", "elevation_rad", "5.0e-6")
set_value("change_detection", "enabled", "true")
set_value("change_detection", "window_epochs", "60")
set_value("change_detection", "probability", "0.999999")
open(sys.argv[2], "w").write("\n".join(lines))
PY
port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
printf 'version: 1\nweb: {listen: "127.0.0.1:%s"}\n' "$port" >"$WORK/web.yaml"
start web "$BIN/radreg-web" --config "$WORK/web.yaml" --domain "$DOMAIN"
start registrar "$BIN/radreg-registrar" --config "$WORK/registrar.yaml" --domain "$DOMAIN"
total=$(run_three_sites max "$scenario")
[ "$total" -gt 0 ] || fail "no plots published"
wait_status 30 "s['accepted'] == $total and s['bias_changes'] >= 1 and s['last_bias_change'].startswith('site B ') and len(s['recent_bias_changes']) == s['bias_changes']" ||
  fail "no change of site B on radreg/status"
grep -q "bias of site B at epoch .*onset epoch .*: a change was located" "$WORK/registrar.log" ||
  fail "the change is not in the registrar's log"
"$BIN/radreg-monitor" --domain "$DOMAIN" --once --timeout 10 >"$WORK/monitor.txt" 2>&1 ||
  fail "radreg-monitor failed"
grep -q "^bias changes located: " "$WORK/monitor.txt" && grep -q "^  B  *detected epoch" "$WORK/monitor.txt" ||
  fail "radreg-monitor does not show the change: $(cat "$WORK/monitor.txt")"
# radreg-web: the change in the page's history (what its charts mark) and counted in /metrics.
curl -sf "http://127.0.0.1:$port/api/history" >"$WORK/history.json" || fail "radreg-web does not answer"
python3 - "$WORK/history.json" <<'PY' || fail "radreg-web's history has no change of site B"
import json, sys
changes = [c for c in json.load(open(sys.argv[1]))["changes"] if c["kind"] == "bias change"]
assert any(c["site_id"] == "B" and c["onset_stamp_ns"] < c["detected_stamp_ns"] for c in changes), changes
PY
# Into a file first: grep -q stops reading at its match, and under pipefail curl's broken pipe
# would fail the check.
curl -sf "http://127.0.0.1:$port/metrics" >"$WORK/metrics.txt" || fail "radreg-web's /metrics does not answer"
grep -q '^radreg_site_bias_changes_total{registrar="[^"]*",site="B"} 1$' "$WORK/metrics.txt" ||
  fail "/metrics does not count site B's change"
if [ -n "$NODE_DIR" ]; then
  source "$TOP/tests/web/lib.sh"
  use_puppeteer "$NODE_DIR"
  node "$NODE_DIR/page_test.mjs" changes "http://127.0.0.1:$port" "$WORK" B >"$WORK/page.json" ||
    fail "the page does not mark site B's change: $(cat "$WORK/page.json")"
  echo "page: $(cat "$WORK/page.json")"
fi
compare_with_sim "$scenario" 1 relinearized
# The same plots offline: the Monte Carlo's run 1, and radreg-sim --replay of its plots.csv (the
# scenario's sites alone as SITES.yaml).
sed '/^targets:/,$d' "$scenario" >"$WORK/sites.yaml"
"$BIN/radreg-sim" --replay "$WORK/sim/plots.csv" --sites "$WORK/sites.yaml" \
  --registrar-config "$WORK/registrar.yaml" --out "$WORK/replay" >"$WORK/replay.log" 2>&1 ||
  fail "radreg-sim --replay failed: $(tail -3 "$WORK/replay.log")"
python3 - "$WORK/status.json" "$WORK/sim/changes.csv" "$WORK/replay/changes.csv" <<'PY' || fail "the live changes differ from radreg-sim's"
import csv, json, sys
live = [(c["site_id"], c["detected_epoch"], c["onset_epoch"], round(c["statistic"], 6))
        for c in json.load(open(sys.argv[1]))["recent_bias_changes"]]
for path in sys.argv[2:]:
    offline = [(r["site"], int(r["detected_epoch"]), int(r["onset_epoch"]), round(float(r["statistic"]), 6))
               for r in csv.DictReader(open(path)) if r["run"] == "1"]
    if offline != live:
        sys.exit(f"live {live}, {path} {offline}")
print("changes (site, detected epoch, onset epoch, GLR):", live)
PY
echo "ok (change: $(python3 -c "import json; print(json.load(open('$WORK/status.json'))['last_bias_change'])"))"
