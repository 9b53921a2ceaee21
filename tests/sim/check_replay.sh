#!/usr/bin/env bash
# radreg-sim --replay: recorded plots (here radreg-sim's own, rows shuffled, CRLF line endings)
# re-processed run by run give the simulator's fused estimate of every run, bit for bit; the
# summary holds each run's final estimate and covariance, and RMSE and NEES when the sites'
# biases are given; mistakes are named.
#   check_replay.sh RADREG_SIM SOURCE_DIR WORK
set -euo pipefail
sim=$1 top=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
"$sim" --scenario "$top/deploy/scenarios/zhang2013.yaml" --runs 4 --dump --no-figures --threads 1 \
  --out "$out/sim" >/dev/null 2>&1 || fail "radreg-sim failed"
# The recording, and SITES.yaml: the scenario's sites block as it stands in the file.
python3 - "$out" "$top/deploy/scenarios/zhang2013.yaml" <<'PY'
import csv, random, sys
out, scenario = sys.argv[1], sys.argv[2]
rows = list(csv.reader(open(f"{out}/sim/plots.csv", newline="")))
body = rows[1:]
random.Random(7).shuffle(body)
with open(f"{out}/recorded.csv", "w", newline="") as f:
    csv.writer(f).writerows([rows[0]] + body)  # CRLF, as Python's csv module writes
text = open(scenario).read()
sites = text[text.index("sites:"):text.index("targets:")]
open(f"{out}/sites.yaml", "w").write("version: 1\n" + sites)
# Without biases: no statistics, the estimates all the same.
no_bias = "\n".join(l for l in sites.splitlines() if "bias:" not in l)
open(f"{out}/sites-no-bias.yaml", "w").write("version: 1\n" + no_bias + "\n")
PY
"$sim" --replay "$out/recorded.csv" --sites "$out/sites.yaml" \
  --registrar-config "$top/tests/fixtures/registrar-relinearized.yaml" --threads 2 \
  --out "$out/replay" >"$out/replay.out" 2>&1 || fail "replay failed: $(cat "$out/replay.out")"
"$sim" --replay "$out/recorded.csv" --sites "$out/sites-no-bias.yaml" \
  --registrar-config "$top/tests/fixtures/registrar-relinearized.yaml" \
  --out "$out/replay-no-bias" >/dev/null 2>&1 || fail "replay without biases failed"
python3 - "$out" <<'PY'
import csv, json, sys
out = sys.argv[1]
j = json.load(open(f"{out}/replay/summary.json"))
assert [r["run"] for r in j["runs"]] == [0, 1, 2, 3], j["runs"]
sim = [r for r in csv.DictReader(open(f"{out}/sim/estimates.csv")) if r["estimate"] == "fused" and r["k"] == "100"]
worst = 0.0
for r in sim:
    run = j["runs"][int(r["run"])]
    assert run["plots"] == 800 and run["accepted"] == 800 and run["co_observations"] == 400, run
    b = run["final"]["bias"][r["site"]]
    for got, want in ((b[r["component"]], float(r["value"])), (b["sd_" + r["component"]], float(r["sd"]))):
        if want == 0.0:  # fixed by the site's model (range gain, time): 0 in both
            assert got == 0.0, (r, got)
            continue
        rel = abs(got - want) / abs(want)
        worst = max(worst, rel)
        assert rel <= 1e-12, (r, got, want)
    assert len(run["final"]["covariance"]) == 100  # 2 sites x 5 parameters, squared
assert j["epochs"][-1] == 100 and len(j["rmse"]["B"]["range_m"]) == len(j["epochs"])
assert len(j["mean_nees"]) == len(j["epochs"]) and j["runs_counted"][-1] == 4
rows = list(csv.DictReader(open(f"{out}/replay/estimates.csv")))
assert len(rows) == 4 * 100 * 2 * 5, len(rows)
k = json.load(open(f"{out}/replay-no-bias/summary.json"))
assert "rmse" not in k and k["runs"][2]["final"] == j["runs"][2]["final"]
print(f"replay equals radreg-sim for every run: worst relative difference {worst:.3g}")
PY
# Mistakes: a bad SITES file, a bad row, --replay without --sites.
printf 'version: 1\nsites:\n  - {id: A, lat_deg: 95, lon_deg: 0, height_m: 0, sigma_range_m: 1, sigma_azimuth_deg: 1, sigma_elevation_deg: 1}\n' >"$out/bad-sites.yaml"
code=0; msg=$("$sim" --replay "$out/recorded.csv" --sites "$out/bad-sites.yaml" --out "$out/x" 2>&1) || code=$?
[ $code -eq 3 ] || fail "bad sites: exit $code"
echo "$msg" | grep -q 'bad-sites.yaml:3: sites\[0\].lat_deg: value "95"' || fail "bad sites message: $msg"
head -3 "$out/sim/plots.csv" >"$out/bad.csv"; echo "0,A,1,1,1000,far,0.1,0.1,0,0,0,0,0" >>"$out/bad.csv"
code=0; msg=$("$sim" --replay "$out/bad.csv" --sites "$out/sites.yaml" --out "$out/x" 2>&1) || code=$?
[ $code -eq 3 ] || fail "bad row: exit $code"
echo "$msg" | grep -q 'bad.csv:4: column range_m: value "far" is not a number' || fail "bad row message: $msg"
code=0; "$sim" --replay "$out/recorded.csv" --out "$out/x" >/dev/null 2>&1 || code=$?
[ $code -eq 2 ] || fail "--replay without --sites: exit $code, want 2"
code=0; "$sim" --out "$out/x" >/dev/null 2>&1 || code=$?
[ $code -eq 2 ] || fail "neither --scenario nor --replay: exit $code, want 2"
# A 2d radar and an ADS-B station (deploy/scenarios/single-radar-adsb.yaml): the radar's altitude
# reports, the station's positions, SITES.yaml's kind and atmosphere go through plots.csv and
# SITES.yaml, and the replay equals the simulator.
adsb=$top/deploy/scenarios/single-radar-adsb.yaml
"$sim" --scenario "$adsb" --runs 2 --dump --no-figures --threads 1 --out "$out/adsb-sim" \
  >/dev/null 2>&1 || fail "radreg-sim (single-radar-adsb) failed"
python3 - "$out" "$adsb" <<'PY'
import sys
out, scenario = sys.argv[1], sys.argv[2]
text = open(scenario).read()
open(f"{out}/adsb-sites.yaml", "w").write("version: 1\n" + text[text.index("sites:"):text.index("targets:")])
PY
"$sim" --replay "$out/adsb-sim/plots.csv" --sites "$out/adsb-sites.yaml" \
  --registrar-config "$top/tests/fixtures/registrar-relinearized.yaml" \
  --out "$out/adsb-replay" >"$out/adsb-replay.out" 2>&1 || fail "ADS-B replay failed: $(cat "$out/adsb-replay.out")"
python3 - "$out" <<'PY'
import csv, json, sys
out = sys.argv[1]
j = json.load(open(f"{out}/adsb-replay/summary.json"))
plots = list(csv.DictReader(open(f"{out}/adsb-sim/plots.csv")))
reports = [p for p in plots if p["site"] == "ADSB"]
assert reports and all(float(p["lat_deg"]) != 0 and float(p["horizontal_sd_m"]) > 37 for p in reports)
radar = [p for p in plots if p["site"] == "R"]  # 2d: the aircraft's altitude reports, in 25 ft steps
assert radar and all(float(p["elevation_rad"]) == 0 and float(p["pressure_altitude_m"]) > 8000 and
                     abs(float(p["pressure_altitude_m"]) / 7.62 - round(float(p["pressure_altitude_m"]) / 7.62)) < 1e-6
                     for p in radar)
sim = [r for r in csv.DictReader(open(f"{out}/adsb-sim/estimates.csv")) if r["estimate"] == "fused" and r["k"] == "600"]
worst = 0.0
for r in sim:
    run = j["runs"][int(r["run"])]
    assert run["accepted"] == run["plots"] == sum(1 for p in plots if p["run"] == r["run"]), run
    b = run["final"]["bias"][r["site"]]
    for got, want in ((b[r["component"]], float(r["value"])), (b["sd_" + r["component"]], float(r["sd"]))):
        if want == 0.0:
            # fixed: the reference's, and the 2d radar's elevation (it measures none)
            assert got == 0.0 and (r["site"] == "ADSB" or r["component"] in ("elevation_rad", "range_gain", "time_s")), (r, got)
            continue
        rel = abs(got - want) / abs(want)
        worst = max(worst, rel)
        assert rel <= 1e-12, (r, got, want)
print(f"ADS-B replay equals radreg-sim for every run: worst relative difference {worst:.3g}")
PY
echo "replay ok"
