#!/usr/bin/env bash
# Installs every Debian 12 package that formation needs to build, render, analyse and test.
# Idempotent: apt-get install -y skips what is already there. Run as root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config ninja-build git
  libmujoco-dev libmujoco-samples libqhull-dev   # MuJoCo 2.2.2; its CMake config needs qhull
  libeigen3-dev
  libosmesa6-dev
  coinor-libipopt-dev
  libsdp-dev
  libblas-dev liblapack-dev libopenblas0-serial   # the BLAS/LAPACK of CSDP, MUMPS (Ipopt)
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  googletest libgtest-dev libgmock-dev
  nlohmann-json3-dev libcli11-dev
  libdlib-dev                                     # the Hungarian algorithm (slot assignment)
  libtbb-dev                                      # oneTBB: the islands' thread pool
  libglfw3-dev                                    # the viewer's window (formation view)
  xvfb xdotool x11-apps                           # its tests: a display, input, X screenshots
  libplplot-dev plplot-driver-cairo
  clang libclang-rt-14-dev
  # The Python module (python/) and its tests: pybind11, numpy/pandas results, Dask sweeps.
  pybind11-dev python3-dev python3-numpy python3-pandas python3-pytest python3-distributed
  python3-tqdm python3-matplotlib
)

if [[ $(id -u) -ne 0 ]]; then
  echo "scripts/setup.sh: must run as root (it calls apt-get install)" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${missing[@]}"
fi

# The system BLAS/LAPACK is OpenBLAS, single-threaded flavour (CSDP and Ipopt's MUMPS call it;
# bench/analysis_bench and design_bench measure it against the reference BLAS). --set is a no-op
# when already selected.
for lib in libblas.so.3 liblapack.so.3; do
  target=/usr/lib/x86_64-linux-gnu/openblas-serial/$lib
  if [[ $(readlink -f "/etc/alternatives/$lib-x86_64-linux-gnu") != "$target" ]]; then
    update-alternatives --set "$lib-x86_64-linux-gnu" "$target"
  fi
done
