#!/usr/bin/env python3
"""Compares a live BiasEstimate (radreg-monitor --once --json) with the fused estimate of one
run and epoch in an estimates.csv (radreg-sim --dump or --replay-asterix), every site's five
components and their sds, to a relative 1e-9.

    same_estimate.py BIAS_JSON ESTIMATES_CSV RUN K [WHAT]

Exit 0: equal (prints the worst relative difference); 3: the CSV has no estimate at K;
1: they differ (the first difference named)."""
import csv
import json
import sys

bias_file, csv_file, run, k = sys.argv[1:5]
what = sys.argv[5] if len(sys.argv) > 5 else "radreg-sim"
bias = json.load(open(bias_file))
rows = [r for r in csv.DictReader(open(csv_file))
        if r["run"] == run and r["estimate"] == "fused" and r["k"] == k]
if not rows:
    print(f"{what} has no estimate of run {run} at k = {k}")
    sys.exit(3)
other = {(r["site"], r["component"]): (float(r["value"]), float(r["sd"])) for r in rows}
worst = 0.0
for n, s in enumerate(bias["sites"]):
    # Range gain and time bias from the appended per-site arrays (0 with sd 0 where fixed).
    live = dict(s)
    for c in ("range_gain", "time_s"):
        live[c], live["sd_" + c] = bias[c][n], bias["sd_" + c][n]
    for c in ("range_m", "azimuth_rad", "elevation_rad", "range_gain", "time_s"):
        v, sd = other[(s["site_id"], c)]
        for got, want in ((live[c], v), (live["sd_" + c], sd)):
            rel = abs(got - want) / max(abs(want), 1e-300)
            worst = max(worst, rel)
            if rel > 1e-9:
                print(f"{s['site_id']} {c}: live {got!r}, {what} {want!r} (relative {rel:.3g})")
                sys.exit(1)
print(f"estimate equals {what}: worst relative difference {worst:.3g}")
