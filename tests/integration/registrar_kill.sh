#!/usr/bin/env bash
# A registrar killed with SIGKILL mid-run leaves its shared-memory segments in /dev/shm; a new
# registrar started on the same machine and domain is not hindered by them: it takes other ports
# (services/dds/participant_id.hpp), gets every plot again from the sites' transient-local
# history and its estimate equals radreg-sim's.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$(dirname "$0")/lib.sh"
segments() { ls /dev/shm 2>/dev/null | grep -c '^fastrtps_' || true; }
start registrar "$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN"
sleep 1
start a "$BIN/radreg-site" --config "$TOP/deploy/config/site-a.yaml" --domain "$DOMAIN" --speed 4 --run 2
start b "$BIN/radreg-site" --config "$TOP/deploy/config/site-b.yaml" --domain "$DOMAIN" --speed 4 --run 2
wait_status 20 "s['accepted'] >= 100" || fail "the first registrar never took plots"
still_running a b
before=$(segments)
kill -KILL "$pid_registrar"
wait "$pid_registrar" 2>/dev/null || true
echo "registrar killed with SIGKILL after $(python3 -c "import json; print(json.load(open('$WORK/status.json'))['accepted'])") plots; fastrtps segments in /dev/shm: $before, after the kill: $(segments)"
mv "$WORK/registrar.log" "$WORK/registrar-killed.log"
start registrar "$BIN/radreg-registrar" --config "$TOP/tests/fixtures/registrar-relinearized.yaml" --domain "$DOMAIN"
wait "$pid_a" || fail "site A: $(cat "$WORK/a.log")"
expect_other_ports "$WORK/registrar-killed.log" "$WORK/registrar.log"
wait "$pid_b" || fail "site B: $(cat "$WORK/b.log")"
wait_status 30 "s['received'] == 800 and s['accepted'] == 800 and s['pairs'] == 400" ||
  fail "the restarted registrar did not get every plot: $(tail -5 "$WORK/registrar.log")"
compare_with_sim "$TOP/deploy/scenarios/zhang2013.yaml" 2 relinearized
echo "ok"
