#!/usr/bin/env bash
# THE test command: installs what is missing, builds, runs every ctest label, then the unit
# tests again under ASan+UBSan, then the engine alone (RADREG_WITH_DDS=OFF) built with clang
# with its unit tests and the fuzzers (label fuzz). Non-zero on any failure.
#   tests/run.sh            everything
#   LABELS=unit tests/run.sh   only the labels given (a ctest -L regex), still with the asan pass
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/.." && pwd)
cd "$top"

start=$(date +%s)
step() { printf '\n==> %s (%ss)\n' "$*" "$(( $(date +%s) - start ))"; }

step "dependencies"
bash deploy/install-deps.sh test
# The compose label's: a Docker engine, Compose and mmdebstrap (for the base image).
if [ -z "${LABELS:-}" ] || [[ compose =~ ${LABELS} ]]; then bash deploy/docker/install-docker.sh; fi

jobs=$(nproc)
step "configure + build: release"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"

step "tests: release (labels: ${LABELS:-all})"
# Tests kill processes on purpose (SIGKILL): free the shared-memory segments no live process
# uses, whatever the outcome.
trap 'fastdds shm clean >/dev/null 2>&1 || true' EXIT
if [ -n "${LABELS:-}" ]; then
  ctest --preset release -L "$LABELS"
else
  ctest --preset release
fi

step "configure + build: asan (ASan + UBSan)"
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs" --target radreg-unit-tests radreg-service-unit-tests

step "tests: asan, label unit"
ctest --preset asan

# One pass for two checks: the engine and radreg-sim build without Fast DDS, and with clang
# (ASan + UBSan, libFuzzer coverage) the unit tests pass and the fuzzers find nothing.
step "configure + build: fuzz (clang; the engine, radreg-sim, unit tests and fuzzers without Fast DDS)"
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$jobs" --target radreg-unit-tests radreg-sim radreg-fuzzers

step "tests: fuzz, labels unit and fuzz"
ctest --preset fuzz

step "all tests passed"
