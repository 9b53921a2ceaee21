#!/usr/bin/env bash
# Installs what is missing, builds, and reproduces section 2 of the paper with
# radreg-sim, once with the paper's estimator and once with radreg's default.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$top"
bash deploy/install-deps.sh sim
cmake --preset release >/dev/null
cmake --build --preset release -j "$(nproc)" --target radreg-sim
out=${OUT:-$top/build/demo}
for estimator in paper relinearized; do
  echo
  echo "==> radreg-sim, zhang2013, estimator $estimator, 1000 runs -> $out/$estimator"
  build/release/bin/radreg-sim --scenario deploy/scenarios/zhang2013.yaml --runs 1000 \
    --estimator "$estimator" --out "$out/$estimator"
done
echo
echo "figures: $out/*/rmse_A.png, rmse_B.png, nees.png"
