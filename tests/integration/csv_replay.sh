#!/usr/bin/env bash
# radreg-site replaying radreg-sim's plots.csv (source: csv, descriptor from the config):
# the registrar's estimate equals radreg-sim's for that run.
BIN=$1 TOP=$2 WORK=$3 DOMAIN=$4
source "$(dirname "$0")/lib.sh"
rm -rf "$WORK" && mkdir -p "$WORK"
"$BIN/radreg-sim" --scenario "$TOP/deploy/scenarios/zhang2013.yaml" --runs 4 --dump --no-figures \
  --threads 1 --out "$WORK/sim" >/dev/null 2>&1 || fail "radreg-sim failed"
write_site() {  # write_site ID LAT LON HEIGHT
  cat >"$WORK/site-$1.yaml" <<YAML
version: 1
site:
  id: $1
  source: csv
  csv: sim/plots.csv
  run: 3
  descriptor: {lat_deg: $2, lon_deg: $3, height_m: $4, sigma_range_m: 400,
               sigma_azimuth_deg: 0.1, sigma_elevation_deg: 0.1}
  speed: max
YAML
}
write_site A 68.92 -137.25 50.93
write_site B 70.17 -124.72 218.9064
start registrar "$BIN/radreg-registrar" --config "$TOP/deploy/config/registrar.yaml" --domain "$DOMAIN"
"$BIN/radreg-site" --config "$WORK/site-A.yaml" --domain "$DOMAIN" >"$WORK/a.log" 2>&1 &
a=$!
"$BIN/radreg-site" --config "$WORK/site-B.yaml" --domain "$DOMAIN" >"$WORK/b.log" 2>&1 || fail "site B: $(cat "$WORK/b.log")"
wait $a || fail "site A: $(cat "$WORK/a.log")"
grep -q "source ended, 400 plots published" "$WORK/a.log" || fail "site A did not replay 400 plots: $(cat "$WORK/a.log")"
wait_status 20 "s['accepted'] == 800 and s['pairs'] == 400" || fail "not every replayed plot arrived"
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 3 relinearized
# A replay file with a bad row is a config error naming the file, the line and the column.
head -5 "$WORK/sim/plots.csv" >"$WORK/bad.csv"
echo "3,A,1,5,notastamp,1,2,0.1" >>"$WORK/bad.csv"
sed 's|csv: sim/plots.csv|csv: bad.csv|; s|run: 3|run: 3|' "$WORK/site-A.yaml" >"$WORK/site-bad.yaml"
code=0
"$BIN/radreg-site" --config "$WORK/site-bad.yaml" --domain "$DOMAIN" >"$WORK/bad.log" 2>&1 || code=$?
[ $code -eq 3 ] || fail "bad CSV gave exit $code: $(cat "$WORK/bad.log")"
grep -q 'bad.csv:6: column stamp_ns: value "notastamp" is not an integer' "$WORK/bad.log" || fail "bad CSV message: $(cat "$WORK/bad.log")"
echo "ok"
