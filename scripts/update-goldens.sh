#!/usr/bin/env bash
# Regenerates the golden images (tests/goldens/images) with OSMesa, the renderer the golden test
# uses. Review the new images before committing them: a golden is a claim that the picture is right.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target neumip-capture neumip-make-test-material
# The synthetic material is regenerated too; material_test checks it equals the generator's output.
build/app/neumip-make-test-material tests/goldens/test.neumip
for scene in tests/goldens/*.json; do
  build/app/neumip-capture --backend osmesa "$scene"
done
