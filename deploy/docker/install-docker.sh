#!/usr/bin/env bash
# Installs what the container tests and deploy/docker need from Debian: the Docker engine
# (docker.io), Compose v1 (docker-compose) and mmdebstrap (to make the debian:12 base image
# where no registry is reachable). Idempotent, non-interactive.
set -euo pipefail
exec bash "$(dirname "${BASH_SOURCE[0]}")/../install-deps.sh" docker.io docker-compose mmdebstrap
