#!/usr/bin/env bash
# Starts a Docker engine when none answers, with every bridge inside 198.51.100.0/24 (a
# documentation range, so that no address of a real network is taken): docker0 on
# 198.51.100.0/26, the networks Compose creates in /28s of 198.51.100.64/26. The engine does
# not touch the host's firewall (--iptables=false): containers talk on their bridge, and
# image builds use the host's network (docker build --network host).
# Prints the engine's pid when it started one (stop it with kill), nothing when one ran
# already. Exit 1 with the reason when none can start.
#   deploy/docker/start-dockerd.sh [LOG_FILE]
set -euo pipefail
log=${1:-/tmp/radreg-dockerd.log}
if docker info >/dev/null 2>&1; then exit 0; fi
command -v dockerd >/dev/null || { echo "start-dockerd: no dockerd (deploy/docker/install-docker.sh)" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || { echo "start-dockerd: needs root" >&2; exit 1; }
dockerd --bip 198.51.100.1/26 --default-address-pool base=198.51.100.64/26,size=28 \
  --iptables=false --ip-masq=false --pidfile /run/radreg-dockerd.pid >"$log" 2>&1 &
pid=$!
for _ in $(seq 60); do
  if docker info >/dev/null 2>&1; then
    # Without its own rules the engine's bridges depend on the host's FORWARD chain: say at
    # once if it drops their traffic, and what to do (deploy/docker/host-forwarding.sh).
    "$(dirname "${BASH_SOURCE[0]}")/host-forwarding.sh" check || true
    echo "$pid"
    exit 0
  fi
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.5
done
kill "$pid" 2>/dev/null || true
echo "start-dockerd: the engine did not start; its log ($log) ends:" >&2
tail -5 "$log" >&2
exit 1
