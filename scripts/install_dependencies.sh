#!/usr/bin/env bash
# Install what gmpm needs on Debian 12 (deal.II 9.4.1 with Trilinos, p4est,
# Open MPI, HDF5; numdiff for the tests; ccache to speed up rebuilds).
# Only installs packages that are missing; extra Debian packages a benchmark
# needs may be given as arguments (e.g. linux-perf).
set -euo pipefail

packages=(libdeal.ii-dev numdiff cmake g++ make ninja-build ccache python3 python3-numpy
  python3-matplotlib "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
    || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
