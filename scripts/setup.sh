#!/usr/bin/env bash
# Installs every package neumip-gl needs on Debian 12 (run as root) and builds it in build/.
# Usage: scripts/setup.sh            # install + build
#        NEUMIP_SKIP_APT=1 scripts/setup.sh   # build only (packages already there)
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  # toolchain and the GL loader generator
  cmake g++ make pkg-config python3-glad python3-jinja2
  # GL back ends: OSMesa (goldens), EGL (headless, GPU or llvmpipe), GLFW (windows)
  libosmesa6-dev libegl-dev libgl-dev libgl1-mesa-dri libglfw3-dev
  # libraries
  libglm-dev libopenimageio-dev openimageio-tools nlohmann-json3-dev libcli11-dev libfmt-dev
  libspdlog-dev libgtest-dev libimgui-dev
  # reference renderer and trainer
  libembree-dev libtorch-dev libopenblas0-pthread
  # viewer tests (a virtual display) and training plots
  xvfb xauth python3-matplotlib python3-openimageio
)

if [ -z "${NEUMIP_SKIP_APT:-}" ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  apt-get install -y --no-install-recommends "${PACKAGES[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
