#!/usr/bin/env python3
"""A live estimate from ASTERIX (radreg-monitor --once --json) against radreg-sim's estimate of
the same run's plots unquantised (--dump: estimates.csv and plots.csv of run 1): every estimated
component within LIMIT of its sd, the sds within 5 %, the fixed ones 0 both ways.

A radar plots every target of a scan at one instant (the simulator's radars do), so all its
stamps share one I048/140 rounding (1/128 s): a clock offset of up to half an LSB, which its
time bias takes up. The expected time bias is the unquantised one plus the mean rounding of that
site's stamps.

    near_unquantised.py BIAS_JSON SIM_DIR LIMIT [WHAT]

Exit 0: within the limit; 3: the live estimate is not the final one yet; 1: beyond it."""
import csv
import json
import sys

bias_file, sim_dir, limit = sys.argv[1], sys.argv[2], float(sys.argv[3])
what = sys.argv[4] if len(sys.argv) > 4 else "ASTERIX"
bias = json.load(open(bias_file))
offset, count = {}, {}
for r in csv.DictReader(open(f"{sim_dir}/plots.csv")):
    if r["run"] != "1":
        continue
    t = int(r["stamp_ns"]) % 86400000000000 * 1e-9
    offset[r["site"]] = offset.get(r["site"], 0.0) + (round(t * 128) / 128 - t)
    count[r["site"]] = count.get(r["site"], 0) + 1
rows = [r for r in csv.DictReader(open(f"{sim_dir}/estimates.csv"))
        if r["run"] == "1" and r["estimate"] == "fused"]
last = max(int(r["k"]) for r in rows)


def at(k):
    return {(r["site"], r["component"]): (float(r["value"]), float(r["sd"]))
            for r in rows if int(r["k"]) == k}


# radreg-sim's estimate at step k is that of epoch k (the last closed at or before it); the live
# one must be the final one: the registrar publishes its last epoch with co-observations.
sim = at(bias["epoch_index"])
if not sim or sim != at(last):
    sys.exit(3)
worst = 0.0
for n, s in enumerate(bias["sites"]):
    s = dict(s)  # range gain and time bias from the appended per-site arrays
    for c in ("range_gain", "time_s"):
        s[c], s["sd_" + c] = bias[c][n], bias["sd_" + c][n]
    for c in ("range_m", "azimuth_rad", "elevation_rad", "range_gain", "time_s"):
        v, sd = sim[(s["site_id"], c)]
        if sd == 0:  # fixed by the site's bias model: 0 both ways
            if s[c] != 0 or v != 0:
                print(f"{s['site_id']} {c}: fixed, yet {s[c]} live and {v} unquantised")
                sys.exit(1)
            continue
        if c == "time_s":
            v += offset[s["site_id"]] / count[s["site_id"]]
        off = abs(s[c] - v) / sd
        worst = max(worst, off)
        if off > limit or abs(s["sd_" + c] / sd - 1) >= 0.05:
            print(f"{s['site_id']} {c}: {s[c]} +- {s['sd_' + c]} live, {v} +- {sd} unquantised "
                  f"({off:.3f} sd, limit {limit})")
            sys.exit(1)
print(f"estimate from {what} equals the unquantised one within {worst:.3f} sd (limit {limit})")
