#!/usr/bin/env bash
# Installs what skyrender needs to build and test on Debian 12, only what is missing.
# Usage: scripts/install-deps.sh [extra packages...]
set -euo pipefail
packages=(cmake g++ make ninja-build pkgconf
  libopenimageio-dev openimageio-tools libopencolorio-dev opencolorio-tools
  libembree-dev libglm-dev libceres-dev libcli11-dev libyaml-cpp-dev
  libgtest-dev libtbb-dev libbenchmark-dev libdeflate-dev ccache "$@")
# One install at a time: two tests that install what they need (the farm tests run side by side)
# would otherwise race for apt's lock, and the loser fail ("Could not get lock
# /var/lib/dpkg/lock-frontend"). The second waits here, then finds the packages installed. A
# lock held by another apt user is waited for too (DPkg::Lock::Timeout, seconds).
exec 9>"${TMPDIR:-/tmp}/skyrender-install-deps-$(id -u).lock"
flock 9
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
"${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=600 update -qq
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get -o DPkg::Lock::Timeout=600 install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
