#!/usr/bin/env bash
# radreg-sim end to end: exit codes, and that every promised output is there and well formed.
set -euo pipefail
sim=$1 scenario=$2 out=$3
rm -rf "$out" && mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }

grep -q -- '--estimator' <<<"$("$sim" --help)" || fail "--help does not list --estimator"
grep -q '^radreg ' <<<"$("$sim" --version)" || fail "--version"
set +e
"$sim" --scenario "$scenario" --estimator ekf >/dev/null 2>&1; [ $? -eq 2 ] || fail "bad estimator: want exit 2"
printf 'version: 1\nsites: []\n' > "$out/bad.yaml"
msg=$("$sim" --scenario "$out/bad.yaml" 2>&1); code=$?
set -e
[ $code -eq 3 ] || fail "bad scenario: want exit 3, got $code"
echo "$msg" | grep -q "bad.yaml:2: sites" || fail "bad scenario message: $msg"

"$sim" --scenario "$scenario" --runs 20 --threads 2 --out "$out/run" --dump >"$out/stdout" 2>"$out/stderr"
for f in summary.json rmse.csv plots.csv estimates.csv rmse_A.png rmse_B.png nees.png; do
  [ -s "$out/run/$f" ] || fail "missing $f"
done
grep -q '20/20 runs' "$out/stderr" || fail "no progress on stderr"
python3 - "$out/run" <<'PY'
import csv, json, sys
d = sys.argv[1]
j = json.load(open(f"{d}/summary.json"))
for key in ("scenario", "estimator", "runs", "seed", "steps", "sites", "rmse", "crlb", "nees"):
    assert key in j, key
assert j["runs"] == 20 and j["steps"] == 100 and j["sites"] == ["A", "B"], j
for est in ("fused", "target/1", "target/2", "target/3", "target/4"):
    for s in ("A", "B"):
        for c in ("range_m", "azimuth_rad", "elevation_rad"):
            assert len(j["rmse"][est][s][c]) == 100, (est, s, c)
    assert len(j["nees"][est]) == 100
assert len(j["crlb"]["A"]["range_m"]) == 100
plots = list(csv.DictReader(open(f"{d}/plots.csv")))
assert len(plots) == 20 * 100 * 2 * 4, len(plots)
assert list(plots[0]) == ["run", "site", "target", "k", "stamp_ns", "range_m", "azimuth_rad",
                          "elevation_rad", "lat_deg", "lon_deg", "height_m", "horizontal_sd_m", "pressure_altitude_m"]
rows = sum(1 for _ in open(f"{d}/estimates.csv")) - 1
assert rows == 20 * 100 * 5 * 2 * 5, rows  # 5 components per site
head = next(csv.reader(open(f"{d}/rmse.csv")))
assert head[:1] == ["estimator"] and "crlb" in head, head
print("sim outputs ok")
PY
