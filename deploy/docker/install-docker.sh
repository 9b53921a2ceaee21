#!/usr/bin/env bash
# Installs what the container tests and deploy/docker need from Debian: the Docker engine
# (docker.io), Compose v1 (docker-compose) and mmdebstrap (to make the debian:12 base image
# where no registry is reachable). Idempotent, non-interactive.
set -euo pipefail
packages=(docker.io docker-compose mmdebstrap)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-docker: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-docker: installing ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-docker: done"
