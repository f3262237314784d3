#!/usr/bin/env bash
# Installs bedlab's build and runtime dependencies from Debian bookworm (idempotent, as root).
# --no-install-recommends matters: with recommends some packages remove libvtk9-dev.
# ffmpeg encodes the movies (bedlab-cli movie, run --movie, the GUI's replay export); without
# recommends it installs only the program and its codec libraries.
# libopenmpi-dev + openmpi-bin: decomposed LBM-DEM runs (mpirun -np P bedlab-cli run ...) and the
# "mpi" tests (libvtk9-dev pulls in the library already; the launcher is openmpi-bin).
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config
  libvtk9-dev qt6-base-dev libqt6opengl6-dev libeigen3-dev libhdf5-dev libosmesa6-dev
  nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth xdotool imagemagick fonts-dejavu-core hdf5-tools
  ffmpeg
  libopenmpi-dev openmpi-bin
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PKGS[@]} packages present"
  exit 0
fi
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -q
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${PKGS[@]}"
