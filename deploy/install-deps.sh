#!/usr/bin/env bash
# Installs the Debian packages radreg needs, for what is about to run:
#   install-deps.sh build   to build every target (libraries, executables, tests, benchmarks)
#   install-deps.sh demo    build + what the demo runs (the web view's chart.js and leaflet)
#   install-deps.sh sim     build + gnuplot (run-sim-demo.sh draws the paper's figures)
#   install-deps.sh [test]  everything the tests use (the default)
#   install-deps.sh PKG...  those packages (deploy/docker/install-docker.sh)
# Non-interactive and idempotent: when everything is present it only checks and exits.
set -euo pipefail

build=(
  build-essential cmake ninja-build pkg-config git
  # middleware and its code generator
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # DDS-Security: its files checked (OpenSSL, tinyxml2), certificates made (openssl)
  libssl-dev libtinyxml2-dev openssl
  # engine libraries
  libeigen3-dev libgeographiclib-dev libspdlog-dev libfmt-dev libyaml-cpp-dev
  libcli11-dev nlohmann-json3-dev libconcurrentqueue-dev
  # packet captures of ASTERIX feeds (pcap, pcapng)
  libpcap-dev
  # radreg-web's HTTP server
  libcpp-httplib-dev
  # the tests and benchmarks are targets of every build
  libgtest-dev libgmock-dev libbenchmark-dev
)
demo=(
  # radreg-web's page: charts and map, served from the machine; the demo's scripts
  libjs-chart.js libjs-leaflet procps
)
sim=(gnuplot-nox)
test=(
  clang-format iproute2 procps python3
  # the forwarding check's test (deploy/docker/host-forwarding.sh)
  iptables iputils-ping
  # radreg-web's browser test (Chromium, puppeteer-core)
  libjs-chart.js libjs-leaflet chromium
  # ASTERIX checked against Wireshark's dissector; fuzzing (clang with libFuzzer)
  tshark clang libclang-rt-14-dev
  # figures
  gnuplot-nox
)

profile=${1:-test}
case $profile in
  build) packages=("${build[@]}") ;;
  demo) packages=("${build[@]}" "${demo[@]}") ;;
  sim) packages=("${build[@]}" "${sim[@]}") ;;
  test)
    packages=("${build[@]}" "${test[@]}")
    # npm for the browser test's puppeteer-core: Debian's, unless a node with its own npm is there.
    if ! command -v npm >/dev/null 2>&1; then packages+=(npm); fi
    ;;
  *) packages=("$@") ;;
esac

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps ($profile): all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
