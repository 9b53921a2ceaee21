#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs the distributed service on the
# paper's scenario: a registrar, sites A and B publishing Monte Carlo run 0 at 3.5x real time
# (100 s of radar data in about 30 s), and a monitor showing the fused bias converging. Ends with
# the estimate +- sd against the scenario's true bias, stops everything it started, exits 0.
#   RADREG_DOMAIN=N   DDS domain to use (default 42)
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
bash deploy/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target radreg-registrar radreg-site radreg-monitor

bin=build/release/bin
domain=${RADREG_DOMAIN:-42}
logs=build/demo/logs
mkdir -p "$logs"
pids=()
cleanup() {
  for pid in "${pids[@]}"; do kill -INT "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap cleanup EXIT

echo "==> registrar, sites A and B, monitor on DDS domain $domain (logs in $logs)"
$bin/radreg-registrar --config deploy/config/registrar.yaml --domain "$domain" >"$logs/registrar.log" 2>&1 &
pids+=($!)
$bin/radreg-monitor --domain "$domain" --every 5 &
pids+=($!)
monitor_pid=$!
$bin/radreg-site --config deploy/config/site-a.yaml --domain "$domain" --speed 3.5 >"$logs/site-a.log" 2>&1 &
site_a=$!
$bin/radreg-site --config deploy/config/site-b.yaml --domain "$domain" --speed 3.5 >"$logs/site-b.log" 2>&1 &
site_b=$!
status=0
wait "$site_a" || { echo "site A failed:"; cat "$logs/site-a.log"; status=1; }
wait "$site_b" || { echo "site B failed:"; cat "$logs/site-b.log"; status=1; }
# The registrar closes the last epoch once no plot came for idle_flush_s (2 s).
sleep 3
kill -INT "$monitor_pid" 2>/dev/null || true
wait "$monitor_pid" 2>/dev/null || true
echo
$bin/radreg-monitor --domain "$domain" --once --timeout 10 --truth deploy/scenarios/zhang2013.yaml || status=1
[ $status -eq 0 ] || { echo "registrar log:"; cat "$logs/registrar.log"; }
exit $status
