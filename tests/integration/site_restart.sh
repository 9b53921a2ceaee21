#!/usr/bin/env bash
# A site restarted mid-run on a live feed: site A replays the first half of its plots, exits,
# and a new process replays the second half (its sequence numbers start again at 1). The
# registrar recognises the new incarnation, uses every plot of both halves, and its estimate
# equals radreg-sim's on the whole run.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
"$BIN/radreg-sim" --scenario "$TOP/deploy/scenarios/zhang2013.yaml" --runs 4 --dump --no-figures \
  --threads 1 --out "$WORK/sim-all" >/dev/null 2>&1 || fail "radreg-sim failed"
# Run 3 of site A in two halves by stamp; site B replays the whole run.
python3 - "$WORK/sim-all/plots.csv" "$WORK" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
fields = list(rows[0].keys())
a = sorted((r for r in rows if r["run"] == "3" and r["site"] == "A"), key=lambda r: int(r["stamp_ns"]))
stamps = sorted({int(r["stamp_ns"]) for r in a})
half = stamps[len(stamps) // 2]
for name, part in (("a1", [r for r in a if int(r["stamp_ns"]) < half]),
                   ("a2", [r for r in a if int(r["stamp_ns"]) >= half])):
    with open(f"{sys.argv[2]}/{name}.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        w.writerows(part)
    print(name, len(part), file=sys.stderr)
PY
write_site() {  # write_site NAME ID CSV
  cat >"$WORK/site-$1.yaml" <<YAML
version: 1
site:
  id: $2
  source: csv
  csv: $3
  run: 3
  scenario: $TOP/deploy/scenarios/zhang2013.yaml
  speed: 4
YAML
}
write_site a1 A a1.csv
write_site a2 A a2.csv
write_site b B "$WORK/sim-all/plots.csv"
start registrar "$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN"
"$BIN/radreg-site" --config "$WORK/site-b.yaml" --domain "$DOMAIN" >"$WORK/b.log" 2>&1 &
b=$!
"$BIN/radreg-site" --config "$WORK/site-a1.yaml" --domain "$DOMAIN" >"$WORK/a1.log" 2>&1 || fail "site A, first half: $(cat "$WORK/a1.log")"
grep -q "source ended, 200 plots published" "$WORK/a1.log" || fail "site A's first half: $(cat "$WORK/a1.log")"
"$BIN/radreg-site" --config "$WORK/site-a2.yaml" --domain "$DOMAIN" >"$WORK/a2.log" 2>&1 || fail "site A, second half: $(cat "$WORK/a2.log")"
grep -q "source ended, 200 plots published" "$WORK/a2.log" || fail "site A's second half: $(cat "$WORK/a2.log")"
wait $b || fail "site B: $(cat "$WORK/b.log")"
wait_status 30 "s['received'] == 800 and s['accepted'] == 800 and s['pairs'] == 400 and s['site_restarts'] == 1 and s['last_site_restart'].startswith('site A: incarnation ')" ||
  fail "not every plot of both incarnations was used"
grep -q "site A restarted: incarnation" "$WORK/registrar.log" || fail "the restart was not logged: $(tail -5 "$WORK/registrar.log")"
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 3 relinearized
echo "ok"
