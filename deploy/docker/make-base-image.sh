#!/usr/bin/env bash
# Makes the debian:12 image locally when no registry is reachable: a minbase bookworm from
# this machine's own apt sources and apt options (so the same mirror and settings apt uses
# here), imported as debian:12. Does nothing when the image exists. ~45 s.
#   deploy/docker/make-base-image.sh [TAG]     (default debian:12)
set -euo pipefail
tag=${1:-debian:12}
if docker image inspect "$tag" >/dev/null 2>&1; then
  echo "make-base-image: $tag present"
  exit 0
fi
command -v mmdebstrap >/dev/null || { echo "make-base-image: mmdebstrap missing (deploy/docker/install-docker.sh)" >&2; exit 1; }
sources=()
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list /etc/apt/sources.list.d/*.sources; do
  [ -s "$f" ] && grep -qv '^\s*\(#\|$\)' "$f" && sources+=("$f")
done
[ ${#sources[@]} -gt 0 ] || { echo "make-base-image: no apt sources in /etc/apt" >&2; exit 1; }
options=()
for f in /etc/apt/apt.conf /etc/apt/apt.conf.d/*; do [ -f "$f" ] && options+=("--aptopt=$f"); done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "make-base-image: mmdebstrap --variant=minbase bookworm from ${sources[*]}"
mmdebstrap --variant=minbase --quiet "${options[@]}" bookworm "$out/rootfs.tar" "${sources[@]}"
docker import "$out/rootfs.tar" "$tag" >/dev/null
echo "make-base-image: $tag imported ($(docker image inspect -f '{{.Size}}' "$tag" | awk '{printf "%.0f MB", $1/1e6}'))"
