#!/usr/bin/env bash
# The layers of common/ as includes: each library's sources include only the libraries below it
# and their own dependencies; and Fast DDS in services/dds/ alone. Fails naming the file and
# the include or use that crosses a layer.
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
# The engine's folders (common/core/CMakeLists.txt): each uses only itself and the folders
# before it in this order, public headers and private ones alike.
concerns=(base geometry estimation settings fusion pipeline)
declare -A concern_of
for i in "${!concerns[@]}"; do
  for f in "$top/common/core/${concerns[$i]}"/include/radreg/core/*.hpp "$top/common/core/${concerns[$i]}"/src/*.hpp; do
    [ -e "$f" ] && concern_of[$(basename "$f")]=$i
  done
done
for i in "${!concerns[@]}"; do
  while IFS=: read -r file line header; do
    name=$(basename "$header")
    j=${concern_of[$name]:-}
    if [ -z "$j" ]; then
      echo "FAIL: $file:$line includes $header, which no folder of common/core holds"
      status=1
    elif [ "$j" -gt "$i" ]; then
      echo "FAIL: $file:$line: common/core/${concerns[$i]} includes $header of common/core/${concerns[$j]}, a folder after it"
      status=1
    fi
  done < <(grep -rnoE '^#include "[^"]+\.hpp"' "$top/common/core/${concerns[$i]}" | sed -E 's/#include "([^"]+)"/\1/')
done
# services/: Fast DDS only in its adapter. The others hold dds::Reader<T> and dds::Writer<T>
# (services/dds/endpoints.hpp), never Fast DDS's entities, and take samples with Reader::take.
hits=$(grep -rnE "^#include [<\"](fastdds|fastrtps|fastcdr)/|eprosima::|DataReader\b|DataWriter\b|take_next_sample|fdds::" \
  --include='*.cpp' --include='*.hpp' --include='*.h' "$top/services" | grep -v "^$top/services/dds/" || true)
if [ -n "$hits" ]; then
  echo "FAIL: services/ outside services/dds uses Fast DDS (only the adapter may; use dds::Reader<T>, dds::Writer<T>):"
  echo "$hits"
  status=1
fi
[ $status -eq 0 ] && echo "layers ok: core (base < geometry < estimation < settings < fusion < pipeline) < asterix, core < config < sim, config < app; no DDS in common/; Fast DDS only in services/dds/"
exit $status
