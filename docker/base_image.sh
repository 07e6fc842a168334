#!/usr/bin/env bash
# Makes a Debian 12 base image from Debian's package archive, for machines that reach no image
# registry (FROM debian:12 cannot be pulled there): mmdebstrap bookworm into a tarball, imported
# into podman as localhost/riser-base:bookworm (or NAME). Build the image on it with
#   podman build --pull=never --build-arg BASE=localhost/riser-base:bookworm -f docker/Dockerfile .
#   docker/base_image.sh [NAME]
set -euo pipefail
name="${1:-localhost/riser-base:bookworm}"
if podman image exists "$name"; then
  echo "docker/base_image.sh: $name exists"
  exit 0
fi
command -v mmdebstrap >/dev/null || { echo "docker/base_image.sh: needs mmdebstrap (apt-get install mmdebstrap)" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mmdebstrap --quiet --variant=minbase --include=ca-certificates bookworm "$work/rootfs.tar" \
  "deb http://deb.debian.org/debian bookworm main" \
  "deb http://deb.debian.org/debian bookworm-updates main" \
  "deb http://deb.debian.org/debian-security bookworm-security main"
podman import --quiet --change 'CMD ["/bin/bash"]' "$work/rootfs.tar" "$name" >/dev/null
echo "docker/base_image.sh: made $name"
