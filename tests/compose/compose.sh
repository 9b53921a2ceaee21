#!/usr/bin/env bash
# ctest -L compose: the shipped compose topology (deploy/docker/compose.yaml: registrar, sites A
# and B, monitor) in real containers. Builds the image of deploy/docker/Dockerfile (multi-stage,
# non-root) with the executables of the release build under test (RADREG_PREBUILT), and
# runs the paper's run 0 with the sites at 5x real time, kills the registrar's container with
# SIGKILL mid-run once it has written its first checkpoint (every 10 s) and starts it again:
# it restores the checkpoint from its volume and the sites' history gives it the rest. Every
# plot is accepted once, the healthcheck says healthy, the final estimate equals radreg-sim's,
# and `down -v` leaves nothing behind. Then the same with DDS-Security (compose-secure.yaml: an
# identity per container made at the start, in a volume only that container mounts): the
# estimate equals the plain run's to 1e-9, and a stranger container on the network (no
# identity) gets no estimate and delivers no plot.
# Starts a Docker engine when none runs (deploy/docker/start-dockerd.sh: bridges inside
# 198.51.100.0/24) and stops it at the end; exits 77 (skipped) where no engine can run.
BIN=$1 TOP=$2 WORK=$3
rm -rf "$WORK" && mkdir -p "$WORK"
source "$TOP/tests/integration/lib.sh"
skip() { echo "SKIPPED: $*" >&2; exit 77; }
t0=$(date +%s)
elapsed() { echo "$(( $(date +%s) - t0 )) s"; }

command -v docker >/dev/null && command -v dockerd >/dev/null ||
  skip "no Docker engine installed (deploy/docker/install-docker.sh installs Debian's docker.io)"
if command -v docker-compose >/dev/null; then
  compose=(docker-compose)
elif docker compose version >/dev/null 2>&1; then
  compose=(docker compose)
else
  skip "neither docker-compose (v1) nor docker compose (v2) is installed"
fi
had_docker0=0
ip link show docker0 >/dev/null 2>&1 && had_docker0=1
engine_pid=$("$TOP/deploy/docker/start-dockerd.sh" "$WORK/dockerd.log") ||
  skip "no Docker engine can start here (see above)"
[ -n "$engine_pid" ] && echo "started a Docker engine (pid $engine_pid); it is stopped at the end"

project=radregtest$$
# A host left by a Docker engine with its defaults drops forwarded traffic, and this engine
# (--iptables=false) adds no rule: let the test's own subnet through, and take the rule back.
subnet=198.51.100.208/28 forward_tag=radreg-compose-$project allowed=0
if ! "$TOP/deploy/docker/host-forwarding.sh" check 2>"$WORK/forwarding.txt"; then
  cat "$WORK/forwarding.txt" >&2
  "$TOP/deploy/docker/host-forwarding.sh" allow "$subnet" "$forward_tag" ||
    fail "this host drops forwarded traffic and no rule for $subnet could be added (see above)"
  allowed=1
fi
# The test's own: the sites faster, and the bridge pinned inside 198.51.100.0/24 whichever
# engine runs (one started here would choose from there anyway).
overrides() {  # overrides FILE CONFIG_A CONFIG_B
  cat >"$1" <<YAML
services:
  site-a:
    command: [radreg-site, --config, $2, --speed, "5"]
  site-b:
    command: [radreg-site, --config, $3, --speed, "5"]
networks:
  radar:
    ipam:
      config: [{subnet: $subnet}]
YAML
}
overrides "$WORK/override.yaml" /etc/radreg/config/site-a.yaml /etc/radreg/config/site-b.yaml
identity=/var/lib/radreg/identity
overrides "$WORK/override-secure.yaml" $identity/config.yaml $identity/config.yaml
dc() { "${compose[@]}" -p "$project" -f "$TOP/deploy/docker/compose.yaml" -f "$WORK/override.yaml" "$@"; }
dcs() {
  "${compose[@]}" -p "$project" -f "$TOP/deploy/docker/compose.yaml" \
    -f "$TOP/deploy/docker/compose-secure.yaml" -f "$WORK/override-secure.yaml" "$@"
}
teardown() {
  dcs down -v --remove-orphans >"$WORK/down.log" 2>&1 || true
  [ "$allowed" -eq 0 ] || "$TOP/deploy/docker/host-forwarding.sh" revoke "$subnet" "$forward_tag" || true
  if [ -n "${engine_pid:-}" ]; then
    kill -TERM "$engine_pid" 2>/dev/null || true
    for _ in $(seq 100); do kill -0 "$engine_pid" 2>/dev/null || break; sleep 0.2; done
    kill -KILL "$engine_pid" 2>/dev/null || true
    # dockerd leaves its bridge behind when it stops: remove the one it made for this test.
    [ "$had_docker0" -eq 1 ] || ip link del docker0 2>/dev/null || true
  fi
}
trap 'teardown; cleanup' EXIT

"$TOP/deploy/docker/make-base-image.sh" || fail "no debian:12 base image"
# The image of deploy/docker/Dockerfile, with the executables of the release build under test
# (RADREG_PREBUILT): compiling them again in the build stage would take 6 minutes of these 2
# cores and test nothing the release build has not. The context is the tree's files as git
# sees them (tracked and new, not ignored), as `docker build` of the repository would send.
context=$WORK/context
mkdir -p "$context/prebuilt"
(cd "$TOP" && git ls-files -z --cached --others --exclude-standard |
  xargs -0 cp --parents -t "$context" 2>/dev/null) || fail "cannot copy the tree into $context"
cp "$BIN"/radreg-registrar "$BIN"/radreg-site "$BIN"/radreg-monitor "$BIN"/radreg-sim "$context/prebuilt/"
echo "building the image from $BIN's executables ($(elapsed))"
docker build --network host -f "$context/deploy/docker/Dockerfile" --build-arg RADREG_PREBUILT=1 \
  -t radreg:latest "$context" >"$WORK/build.log" 2>&1 ||
  { tail -20 "$WORK/build.log"; fail "the image did not build"; }
size=$(docker image inspect -f '{{.Size}}' radreg:latest)
echo "image radreg:latest built: $(awk -v s="$size" 'BEGIN {printf "%.0f MB", s / 1e6}') ($(elapsed))"

dc up -d >"$WORK/up.log" 2>&1 || { cat "$WORK/up.log"; fail "compose up failed"; }
registrar=$(dc ps -q registrar)
[ -n "$registrar" ] || fail "no registrar container"
monitor_opts=()  # the monitor's in the registrar's container: with security, its identity's
status() {  # the registrar's status, read with the monitor inside its own container
  docker exec "$registrar" radreg-monitor "${monitor_opts[@]}" --once --json --status --timeout 5 \
    >"$WORK/status.json" 2>/dev/null
}
wait_accepted() {  # wait_accepted TIMEOUT_S PY_CONDITION
  local deadline=$(( $(date +%s) + $1 ))
  while [ "$(date +%s)" -lt "$deadline" ]; do
    status && python3 -c "import json,sys; s=json.load(open('$WORK/status.json')); sys.exit(0 if ($2) else 1)" && return 0
    sleep 1
  done
  echo "last status: $(cat "$WORK/status.json" 2>/dev/null)" >&2
  return 1
}
[ "$(docker exec "$registrar" id -u)" = 10001 ] || fail "the registrar does not run as the radreg user"
wait_accepted 90 "s['accepted'] >= 300" || fail "the registrar never took 300 plots: $(docker logs --tail 5 "$registrar" 2>&1)"
checkpoint=/var/lib/radreg/state/registrar.ckpt
for _ in $(seq 30); do docker exec "$registrar" test -s "$checkpoint" && break; sleep 0.5; done
docker exec "$registrar" test -s "$checkpoint" || fail "the registrar wrote no checkpoint"
status || fail "no status"
at=$(python3 -c "import json; print(json.load(open('$WORK/status.json'))['accepted'])")
docker kill -s KILL "$registrar" >/dev/null
echo "registrar container killed with SIGKILL after >= $at accepted plots ($(elapsed))"
sleep 2
docker start "$registrar" >/dev/null
for _ in $(seq 30); do docker logs "$registrar" 2>&1 | grep -q "restored" && break; sleep 0.5; done
docker logs "$registrar" 2>&1 | grep "checkpoint.*restored" || fail "the restarted registrar did not restore its checkpoint"
wait_accepted 120 "s['accepted'] == 800 and s['pairs'] == 400" ||
  fail "not every plot was accepted once after the restart"
echo "after the restart: 800 of 800 plots accepted once, 400 pairs ($(elapsed))"

"$BIN/radreg-sim" --scenario "$TOP/deploy/scenarios/zhang2013.yaml" --runs 1 --estimator relinearized \
  --dump --no-figures --threads 1 --out "$WORK/sim" >/dev/null 2>&1 || fail "radreg-sim failed"
# final_estimate WHAT CONTAINER [MONITOR OPTION...]: the estimate read in CONTAINER becomes
# radreg-sim's final one (in $WORK/bias.json).
final_estimate() {
  local what=$1 container=$2 rc
  shift 2
  for _ in $(seq 20); do
    docker exec "$container" radreg-monitor "$@" --once --json --timeout 10 >"$WORK/bias.json" 2>/dev/null ||
      fail "$what: no BiasEstimate"
    rc=0
    check_final_estimate 0 || rc=$?
    [ "$rc" -eq 0 ] && return 0
    [ "$rc" -eq 3 ] || fail "$what: the containers' estimate differs from radreg-sim's"
    sleep 1
  done
  fail "$what: the containers' estimate never became radreg-sim's final one"
}
healthy() {  # healthy WHAT: the registrar's container becomes healthy
  local health
  for _ in $(seq 90); do
    health=$(docker inspect -f '{{.State.Health.Status}}' "$registrar")
    [ "$health" = healthy ] && break
    sleep 1
  done
  [ "$health" = healthy ] || fail "$1: the registrar's healthcheck says $health"
  echo "$1: registrar container healthy ($(elapsed))"
}
final_estimate plain "$registrar"
healthy plain

cp "$WORK/bias.json" "$WORK/bias-plain.json"

down_and_check() {  # down_and_check COMPOSE_FUNCTION
  "$1" down -v --remove-orphans >"$WORK/down.log" 2>&1 || { cat "$WORK/down.log"; fail "compose down failed"; }
  local left
  left=$(docker ps -aq --filter "label=com.docker.compose.project=$project")
  left+=$(docker network ls -q --filter "label=com.docker.compose.project=$project")
  left+=$(docker volume ls -q --filter "label=com.docker.compose.project=$project")
  [ -z "$left" ] || fail "down left containers, networks or volumes: $left"
  echo "down: no container, network or volume of the project left ($(elapsed))"
}
down_and_check dc

# The same topology with DDS-Security.
dcs up -d >"$WORK/up-secure.log" 2>&1 || { cat "$WORK/up-secure.log"; fail "compose up (secure) failed"; }
identities=$(dcs ps -q identities)
[ "$(docker inspect -f '{{.State.ExitCode}}' "$identities")" = 0 ] ||
  fail "the identities container failed: $(docker logs --tail 5 "$identities" 2>&1)"
docker logs "$identities" 2>&1 | grep "^made /pki" || fail "the identities container made no identity"
registrar=$(dcs ps -q registrar)
monitor=$(dcs ps -q monitor)
monitor_opts=(--config $identity/health.yaml)
for c in registrar site-a site-b monitor; do
  id=$(dcs ps -q $c)
  mounts=$(docker inspect -f '{{range .Mounts}}{{.Name}}:{{.Destination}}:{{.RW}} {{end}}' "$id")
  # Its own identity only, read-only; no container but `identities` holds the CAs' keys.
  [ "$(echo "$mounts" | grep -o "pki-[a-z-]*" | sort -u)" = "pki-$c" ] ||
    fail "$c mounts another identity's volume or none: $mounts"
  echo "$mounts" | grep -q "pki-$c:$identity:false" || fail "$c's identity is not read-only: $mounts"
done
docker exec "$registrar" grep -q "^  security: {identity_ca:" $identity/config.yaml ||
  fail "the registrar's config has no security section"
# A stranger on the network, without identity: no estimate, and its plots go nowhere.
network=$(docker network ls -q --filter "label=com.docker.compose.project=$project")
docker run --rm --network "$network" radreg:latest radreg-site --config /etc/radreg/config/site-a.yaml \
  --speed max >"$WORK/stranger-site.log" 2>&1 &
stranger_site=$!
rc=0
docker run --rm --network "$network" radreg:latest radreg-monitor --once --json --timeout 15 \
  >"$WORK/stranger-monitor.log" 2>&1 || rc=$?
[ "$rc" -eq 4 ] || fail "the stranger's monitor exited $rc, not 4 (timeout): $(tail -3 "$WORK/stranger-monitor.log")"
grep -q "no BiasEstimate" "$WORK/stranger-monitor.log" || fail "the stranger's monitor got an estimate"
echo "stranger: no BiasEstimate in 15 s without an identity"
wait_accepted 120 "s['accepted'] == 800 and s['pairs'] == 400" ||
  fail "secure: not every plot was accepted once"
rc=0
wait "$stranger_site" || rc=$?
[ "$rc" -eq 1 ] && grep -q "no registrar subscribed" "$WORK/stranger-site.log" ||
  fail "the stranger's site exited $rc: $(tail -3 "$WORK/stranger-site.log")"
status || fail "no status"
python3 -c "import json,sys; s=json.load(open('$WORK/status.json')); sys.exit(0 if s['received'] == 800 else 1)" ||
  fail "the registrar received plots besides the sites' 800: $(cat "$WORK/status.json")"
echo "secure: 800 of 800 plots accepted once, none of the stranger's ($(elapsed))"
final_estimate secure "$monitor" --config $identity/config.yaml  # a display's identity
python3 - "$WORK/bias-plain.json" "$WORK/bias.json" <<'PY' || fail "the secure estimate differs from the plain one"
import json, sys
plain, secure = (json.load(open(p)) for p in sys.argv[1:3])
assert plain["epoch_index"] == secure["epoch_index"], (plain["epoch_index"], secure["epoch_index"])
worst = 0.0
for a, b in zip(plain["sites"], secure["sites"], strict=True):
    assert a["site_id"] == b["site_id"]
    for k, v in a.items():
        if isinstance(v, float):
            worst = max(worst, abs(v - b[k]) / max(abs(v), 1e-300))
assert worst <= 1e-9, f"worst relative difference {worst}"
print(f"secure estimate = plain estimate: worst relative difference {worst:.1e}")
PY
healthy "secure (the healthcheck by the registrar's own identity)"
down_and_check dcs
if [ "${compose[*]}" = docker-compose ] && docker compose version >/dev/null 2>&1; then
  docker compose -p "$project" -f "$TOP/deploy/docker/compose.yaml" config -q ||
    fail "docker compose (v2) rejects the compose file"
  echo "docker compose (v2) accepts the compose file too"
fi
echo "ok"
