#!/usr/bin/env bash
# Sets up (scripts/setup.sh) and runs every test. This is what CI runs (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
# The shader cache makes the second compile of a shader a lookup instead of an llvmpipe JIT.
export MESA_SHADER_CACHE_DIR="${MESA_SHADER_CACHE_DIR:-$PWD/build/mesa-shader-cache}"
ctest --test-dir build --output-on-failure -j2
