#!/usr/bin/env python3
"""The change detector's false-alarm rate and detection delay against its threshold
(docs/changes.md): on steps-clean.yaml, for each change_detection.probability, the false alarms
per site per 24 h over HOURS of event time, and for steps of A's range and azimuth of 3, 5 and 10
sd (the bound's sd at the step, 150 s) the runs that located it, its median and 95 % delay.
Writes OUT_DIR/table.md, table.csv and, with gnuplot, delay.png (the figure of docs/changes.md:
delay and runs located against the false-alarm rate, one line per step size).

usage: delay_table.py BIN_DIR SOURCE_DIR OUT_DIR [HOURS] [STEP_RUNS]
"""
import csv
import json
import shutil
import subprocess
import sys
from pathlib import Path

BIN, TOP, OUT = Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3])
HOURS = float(sys.argv[4]) if len(sys.argv) > 4 else 200.0
STEP_RUNS = int(sys.argv[5]) if len(sys.argv) > 5 else 200
PROBABILITIES = ["0.9999", "0.99999", "0.999999"]
SIGMAS = [3, 5, 10]
OUT.mkdir(parents=True, exist_ok=True)
clean = (TOP / "deploy/scenarios/steps-clean.yaml").read_text()


def sim(text, name, runs):
    path = OUT / f"{name}.yaml"
    path.write_text(text)
    out = OUT / name
    subprocess.run([str(BIN / "radreg-sim"), "--scenario", str(path), "--runs", str(runs),
                    "--fused-only", "--no-figures", "--out", str(out), "--log-level", "warn"],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return json.loads((out / "summary.json").read_text()), out


def with_probability(text, p):
    old = "    probability: 0.999999\n"
    assert old in text, "steps-clean.yaml's change_detection.probability moved"
    return text.replace(old, f"    probability: {p}\n")


# The bound's sd of A's range and azimuth at the step (150 s).
summary, _ = sim(clean, "bound", 20)
sd_range = summary["crlb"]["A"]["range_m"][149]
sd_azimuth = summary["crlb"]["A"]["azimuth_rad"][149]
print(f"A's sd at 150 s: range {sd_range:.2f} m, azimuth {sd_azimuth * 1e3:.4f} mrad")

runs_clean = int(HOURS * 3600 / 300 + 0.5)
rows = []
for p in PROBABILITIES:
    s, _ = sim(with_probability(clean, p), f"clean-{p}", runs_clean)
    row = {"probability": p, "hours": s["event_hours"], "false_alarms": s["false_alarms"],
           "per_site_day": s["false_alarms_per_site_day"]}
    for k in SIGMAS:
        text = with_probability(clean, p).replace("  steps: 300\n", "  steps: 450\n")
        anchor = "    time_offset_s: 0.7\n"
        step = (f"    bias_steps:\n      - {{t_s: 150, range_m: {k * sd_range:.3f}, "
                f"azimuth_rad: {k * sd_azimuth:.4e}, elevation_rad: 0}}\n")
        text = text.replace(anchor, anchor + step, 1)
        s, out = sim(text, f"step-{p}-{k}", STEP_RUNS)
        b = s["bias_steps"][0]
        row[f"{k}sd"] = (b["detected_runs"], b["detected_runs"] + b["missed_runs"],
                         b["detection_delay_s"]["median"], b["detection_delay_s"]["p95"])
    rows.append(row)
    print(json.dumps(row))

with open(OUT / "table.md", "w") as f:
    f.write("| probability | false alarms per site per 24 h (h of events) |"
            + "".join(f" {k} sd: located, median / 95 % delay |" for k in SIGMAS) + "\n")
    f.write("|---|---|" + "---|" * len(SIGMAS) + "\n")
    for r in rows:
        cells = [f"{r['per_site_day']:.3f} ({r['false_alarms']} in {r['hours']:.0f} h)"]
        for k in SIGMAS:
            d, n, med, p95 = r[f"{k}sd"]
            cells.append(f"{d}/{n}, {med:.0f} / {p95:.0f} s")
        f.write(f"| 1 − {1 - float(r['probability']):.0e} | " + " | ".join(cells) + " |\n")
print((OUT / "table.md").read_text())

with open(OUT / "table.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["probability", "false_alarms_per_site_day", "event_hours", "false_alarms"]
               + [f"{k}sd_{c}" for k in SIGMAS for c in ("located", "runs", "median_s", "p95_s")])
    for r in rows:
        w.writerow([r["probability"], r["per_site_day"], r["hours"], r["false_alarms"]]
                   + [v for k in SIGMAS for v in r[f"{k}sd"]])

# The figure: per step size, the median delay (bars to the 95 % delay) and the share of runs
# located, against each threshold's 1 - probability; each tic names the false-alarm rate that
# threshold gave.
if shutil.which("gnuplot") is None:
    sys.exit("gnuplot is missing: table.md and table.csv written, no figure")
data = OUT / "delay.dat"
with open(data, "w") as f:
    for k in SIGMAS:
        f.write(f"# {k} sd\n")
        for r in rows:
            d, n, med, p95 = r[f"{k}sd"]
            f.write(f"{1 - float(r['probability']):.3e} {med} {p95} {100.0 * d / n:.2f}\n")
        f.write("\n\n")
tics = ", ".join(f"\"1 - {1 - float(r['probability']):.0e}\\n{r['per_site_day']:.2f} / site / day\" "
                 f"{1 - float(r['probability']):.3e}" for r in rows)
plots = ", ".join(
    f"'{data}' index {i} using 1:2:2:3 with yerrorlines lw 2 title '{k} sd step'"
    for i, k in enumerate(SIGMAS))
located = ", ".join(
    f"'{data}' index {i} using 1:4 with linespoints lw 2 title '{k} sd step'"
    for i, k in enumerate(SIGMAS))
script = f"""set terminal pngcairo size 1100,460 noenhanced
set output '{OUT / "delay.png"}'
set multiplot layout 1,2 title 'radreg change detection: steps of site A on steps-clean.yaml ({STEP_RUNS} runs per point; false alarms over {HOURS:.0f} h of clean data)'
set logscale x
set xrange [5e-7:2e-4]
set xtics ({tics})
set bmargin 5
set xlabel 'threshold (1 - probability) and the false alarms it gave' offset 0,-1
set grid
set key top right
set ylabel 'delay after the step, s (median; bar to 95 %)'
set yrange [0:320]
plot {plots}
set ylabel 'runs in which the step was located, %'
set yrange [0:105]
set key bottom right
plot {located}
unset multiplot
"""
subprocess.run(["gnuplot"], input=script, text=True, check=True)
print(f"figure {OUT / 'delay.png'}")
