#!/usr/bin/env bash
# radreg-site replaying radreg-sim's plots.csv (source: csv) with CRLF line endings: the
# registrar's estimate equals radreg-sim's for that run.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
"$BIN/radreg-sim" --scenario "$TOP/deploy/scenarios/zhang2013.yaml" --runs 4 --dump --no-figures \
  --threads 1 --out "$WORK/sim" >/dev/null 2>&1 || fail "radreg-sim failed"
# The replay file as Python's csv module writes it (CRLF line endings), as a user re-exporting
# plots with a script or a spreadsheet would hand it over.
python3 - "$WORK/sim/plots.csv" "$WORK/plots-crlf.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
with open(sys.argv[2], "w", newline="") as f:
    csv.writer(f).writerows(rows)
PY
grep -q $'\r$' "$WORK/plots-crlf.csv" || fail "the replay file has no CRLF line endings"
# Site A takes its descriptor from the scenario, site B from the config: its values are read
# from the scenario file (the paper's site B), not repeated here.
descriptor_b=$(python3 - "$TOP/deploy/scenarios/zhang2013.yaml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
block = text.split("- id: B", 1)[1].split("\n  - id:", 1)[0]
get = lambda k: re.search(rf"^\s*{k}:\s*([-0-9.e]+)", block, re.M).group(1)
keys = ["lat_deg", "lon_deg", "height_m", "sigma_range_m", "sigma_azimuth_deg", "sigma_elevation_deg"]
print("{" + ", ".join(f"{k}: {get(k)}" for k in keys) + "}")
PY
)
write_site() {  # write_site ID DESCRIPTION_LINE
  cat >"$WORK/site-$1.yaml" <<YAML
version: 1
site:
  id: $1
  source: csv
  csv: plots-crlf.csv
  run: 3
  $2
  speed: max
YAML
}
write_site A "scenario: $TOP/deploy/scenarios/zhang2013.yaml"
write_site B "descriptor: $descriptor_b"
start registrar "$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN"
"$BIN/radreg-site" --config "$WORK/site-A.yaml" --domain "$DOMAIN" >"$WORK/a.log" 2>&1 &
a=$!
"$BIN/radreg-site" --config "$WORK/site-B.yaml" --domain "$DOMAIN" >"$WORK/b.log" 2>&1 || fail "site B: $(cat "$WORK/b.log")"
wait $a || fail "site A: $(cat "$WORK/a.log")"
grep -q "source ended, 400 plots published" "$WORK/a.log" || fail "site A did not replay 400 plots: $(cat "$WORK/a.log")"
wait_status 20 "s['accepted'] == 800 and s['pairs'] == 400" || fail "not every replayed plot arrived"
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 3 relinearized
# A replay file with a bad row is a config error naming the file, the line and the column.
head -5 "$WORK/sim/plots.csv" >"$WORK/bad.csv"
echo "3,A,1,5,notastamp,1,2,0.1,0,0,0,0,0" >>"$WORK/bad.csv"
sed 's|csv: plots-crlf.csv|csv: bad.csv|' "$WORK/site-A.yaml" >"$WORK/site-bad.yaml"
code=0
"$BIN/radreg-site" --config "$WORK/site-bad.yaml" --domain "$DOMAIN" >"$WORK/bad.log" 2>&1 || code=$?
[ $code -eq 3 ] || fail "bad CSV gave exit $code: $(cat "$WORK/bad.log")"
grep -q 'bad.csv:6: column stamp_ns: value "notastamp" is not an integer' "$WORK/bad.log" || fail "bad CSV message: $(cat "$WORK/bad.log")"
echo "ok"
