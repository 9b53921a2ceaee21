#!/usr/bin/env bash
# The layers of common/ as includes: each library's sources include only the libraries below it
# and their own dependencies. Fails naming the file and the include that crosses a layer.
#   check_layers.sh SOURCE_DIR
set -euo pipefail
top=$1
status=0
check() {  # check LAYER FORBIDDEN_REGEX WHY
  local layer=$1 forbidden=$2 why=$3
  local hits
  hits=$(grep -rnE "^#include [<\"]($forbidden)" "$top/common/$layer" || true)
  if [ -n "$hits" ]; then
    echo "FAIL: common/$layer $why:"
    echo "$hits"
    status=1
  fi
}
dds='fastdds/|fastrtps/|fastcdr/|radreg\.h|dds/'
check core "yaml-cpp/|CLI/|spdlog/|fmt/|nlohmann/|radreg/(config|sim|app)/|$dds" \
  "(the engine) must need only Eigen, GeographicLib and a queue"
check asterix "yaml-cpp/|CLI/|spdlog/|fmt/|nlohmann/|radreg/(config|sim|app)/|$dds" \
  "(ASTERIX) may use only core"
check config "CLI/|spdlog/|radreg/(sim|app)/|$dds" "(YAML reading) may use only core and yaml-cpp"
check sim "CLI/|spdlog/|radreg/app/|$dds" "(simulation) may not use the app layer or DDS"
check app "radreg/sim/|$dds" "(executable plumbing) may not use sim or DDS"
[ $status -eq 0 ] && echo "layers ok: core < asterix, core < config < sim, config < app; no DDS in common/"
exit $status
