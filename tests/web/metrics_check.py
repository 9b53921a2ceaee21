"""Parses Prometheus text exposition format 0.0.4 strictly (every line a HELP, a TYPE or a sample
of the family announced; label values escaped; values numbers) and checks what radreg-web must
expose. Usage: metrics_check.py FILE SITE..."""
import re
import sys

NAME = r"[a-zA-Z_:][a-zA-Z0-9_:]*"
LABEL = r'[a-zA-Z_][a-zA-Z0-9_]*="(?:[^"\\\n]|\\[\\"n])*"'
SAMPLE = re.compile(rf"^({NAME})(\{{{LABEL}(?:,{LABEL})*\}})? (\S+)$")


def parse(text):
    families, samples, current = {}, [], None
    if not text.endswith("\n"):
        raise ValueError("the exposition does not end with a line feed")
    for n, line in enumerate(text.splitlines(), 1):
        if line.startswith("# HELP "):
            current = line.split(" ", 3)[2]
            families.setdefault(current, {})["help"] = line.split(" ", 3)[3]
        elif line.startswith("# TYPE "):
            _, _, name, kind = line.split(" ")
            if name != current or kind not in ("counter", "gauge", "untyped", "summary", "histogram"):
                raise ValueError(f"line {n}: TYPE {name} {kind}")
            families[name]["type"] = kind
        else:
            m = SAMPLE.match(line)
            if not m:
                raise ValueError(f"line {n}: not a sample: {line!r}")
            name, labels, value = m.groups()
            kind = families.get(current, {}).get("type")
            suffixes = {"histogram": ("_bucket", "_sum", "_count"), "summary": ("_sum", "_count")}
            if name != current and name not in (current + x for x in suffixes.get(kind, ())):
                raise ValueError(f"line {n}: sample of {name} under family {current}")
            float(value)  # NaN, +Inf and -Inf parse too
            samples.append((name, dict(re.findall(r'([a-zA-Z_][a-zA-Z0-9_]*)="((?:[^"\\]|\\.)*)"', labels or "")), float(value)))
    return families, samples


text = open(sys.argv[1]).read()
families, samples = parse(text)
need = ["radreg_plots_received_total", "radreg_plots_accepted_total", "radreg_plots_rejected_total",
        "radreg_pairs_total", "radreg_epochs_closed_total", "radreg_queue_depth",
        "radreg_bias_publications_total", "radreg_build_info", "radreg_close_to_publication_seconds",
        "radreg_bias_received_timestamp_seconds"]
missing = [f for f in need if f not in families]
assert not missing, f"families missing: {missing}"
assert families["radreg_close_to_publication_seconds"]["type"] == "histogram"
for family in ("range_sd_meters", "azimuth_sd_radians", "elevation_sd_radians", "range_meters"):
    sites = {l["site"] for n, l, v in samples if n == "radreg_bias_" + family}
    for site in sys.argv[2:]:
        assert site in sites, f"no radreg_bias_{family} for site {site}"
buckets = [(l["le"], v) for n, l, v in samples if n == "radreg_close_to_publication_seconds_bucket"]
assert buckets and buckets[-1][0] == "+Inf", "the histogram has no +Inf bucket"
values = [v for _, v in buckets]
assert values == sorted(values), f"buckets not cumulative: {buckets}"
count = [v for n, l, v in samples if n == "radreg_close_to_publication_seconds_count"]
assert count and count[0] == values[-1] > 0, f"count {count} and +Inf bucket {values[-1]}"
reasons = {l["reason"] for n, l, v in samples if n == "radreg_plots_rejected_total"}
assert "late" in reasons and "duplicate_sequence" in reasons, f"rejection reasons: {sorted(reasons)}"
accepted = [v for n, l, v in samples if n == "radreg_plots_accepted_total"]
assert accepted and max(accepted) > 0, "no plot accepted"
print(f"metrics: {len(families)} families, {len(samples)} samples parse as Prometheus text")
