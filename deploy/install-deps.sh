#!/usr/bin/env bash
# Installs every Debian package radreg needs to build, test and draw its figures.
# Non-interactive and idempotent: when everything is present it only checks and exits.
set -euo pipefail

packages=(
  # build
  build-essential cmake ninja-build pkg-config git clang-format
  # middleware and its code generator
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # DDS-Security: its files checked (OpenSSL, tinyxml2), certificates made (openssl)
  libssl-dev libtinyxml2-dev openssl
  # engine libraries
  libeigen3-dev libgeographiclib-dev libspdlog-dev libfmt-dev libyaml-cpp-dev
  libcli11-dev nlohmann-json3-dev libconcurrentqueue-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev iproute2 procps python3
  # radreg-web: HTTP, the page's charts and map; its browser test (Chromium, puppeteer-core)
  libcpp-httplib-dev libjs-chart.js libjs-leaflet chromium
  # ASTERIX checked against Wireshark's dissector; fuzzing (clang with libFuzzer)
  tshark clang libclang-rt-14-dev
  # figures
  gnuplot-nox
)

# npm for the browser test's puppeteer-core: Debian's, unless a node with its own npm is there.
if ! command -v npm >/dev/null 2>&1; then packages+=(npm); fi

# With arguments: those packages instead (deploy/docker/install-docker.sh).
if [ $# -gt 0 ]; then packages=("$@"); fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
