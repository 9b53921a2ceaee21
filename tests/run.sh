#!/usr/bin/env bash
# THE test command: installs what is missing, builds, runs every ctest label, then the unit
# tests again under ASan+UBSan, then the engine alone (RADREG_WITH_DDS=OFF) built with clang
# with its unit tests and the fuzzers (label fuzz). Non-zero on any failure.
#   tests/run.sh            everything
#   LABELS=unit tests/run.sh   only the labels given (a ctest -L regex), still with the asan
#                              and fuzz passes
# The two sanitizer builds run in the background while the release tests run, at the lowest
# CPU and I/O priority: the tests mostly wait (on paced radar data, on the network, on timeouts
# of their own) and keep every core they ask for; the builds take what is left. The time of
# each stage is printed at the end (docs/testing.md, "The test command").
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/.." && pwd)
cd "$top"

start=$(date +%s)
last=$start
stages=()
step() {  # step NAME: the stage before it ends here
  local now
  now=$(date +%s)
  [ ${#stages[@]} -eq 0 ] || stages[-1]="${stages[-1]}|$((now - last))"
  stages+=("$*")
  last=$now
  printf '\n==> %s (%ss)\n' "$*" "$((now - start))"
}
summary() {
  local now s
  now=$(date +%s)
  stages[-1]="${stages[-1]}|$((now - last))"
  printf '\n==> time per stage (s)\n'
  for s in "${stages[@]}"; do printf '%6s  %s\n' "${s##*|}" "${s%|*}"; done
  printf '%6s  total\n' "$((now - start))"
}

step "dependencies"
bash deploy/install-deps.sh test
# The compose label's: a Docker engine, Compose and mmdebstrap (for the base image).
if [ -z "${LABELS:-}" ] || [[ compose =~ ${LABELS} ]]; then bash deploy/docker/install-docker.sh; fi

jobs=$(nproc)
step "configure + build: release"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"

# ASan + UBSan with gcc (the unit tests, the services' included), then clang without Fast DDS
# (the engine, radreg-sim, the unit tests and the fuzzers): one after the other, behind the tests.
mkdir -p build
background_log=$top/build/sanitizer-builds.log
# setsid: a process group of their own, which the EXIT trap stops whole.
setsid nice -n 19 ionice -c 3 bash -c '
    set -e
    cmake --preset asan >/dev/null
    cmake --build --preset asan -j "$1" --target radreg-unit-tests radreg-service-unit-tests \
      radreg-dds-unit-tests
    echo "asan build done at $(date +%s)"
    cmake --preset fuzz >/dev/null
    cmake --build --preset fuzz -j "$1" --target radreg-unit-tests radreg-sim radreg-fuzzers
    echo "fuzz build done at $(date +%s)"' _ "$jobs" >"$background_log" 2>&1 &
background=$!
# Tests kill processes on purpose (SIGKILL): free the shared-memory segments no live process
# uses, whatever the outcome; and never leave the background builds running.
trap 'kill -- -$background 2>/dev/null || true; fastdds shm clean >/dev/null 2>&1 || true' EXIT

step "tests: release (labels: ${LABELS:-all}), sanitizer builds behind them"
if [ -n "${LABELS:-}" ]; then
  ctest --preset release -L "$LABELS"
else
  ctest --preset release
fi

step "the rest of the sanitizer builds (asan, fuzz)"
if ! wait "$background"; then
  tail -40 "$background_log"
  echo "tests/run.sh: a sanitizer build failed (whole log: $background_log)" >&2
  exit 1
fi
grep -E "build done at" "$background_log" | while read -r what _ _ _ at; do
  printf '    %s build finished %ss after the start\n' "$what" "$((at - start))"
done

step "tests: asan, label unit"
ctest --preset asan

step "tests: fuzz, labels unit and fuzz"
ctest --preset fuzz

summary
echo "all tests passed"
