#!/usr/bin/env bash
# Makes the training datasets of the shipped materials (docs/reference.md, "Datasets"):
# 200 training + 40 held-out direction pairs at 256² per material, 16 paths per pixel, one
# indirect bounce, seed 1, into datasets/NAME (git-ignored).
#
#   scripts/make-datasets.sh                 # all four, one after the other
#   scripts/make-datasets.sh wool cliff      # only these
#   scripts/make-datasets.sh wool_twisted_wide   # wool_twisted with directions down to 8° above
#                                               # the horizon (|xy| <= 0.99 instead of 0.95)
#
# Environment: BUILD (default build-ref) holds bin neumip-reference; THREADS (default 2).
# The data (dataset.json, image pixels) is the same bit for bit for any THREADS.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build-ref}
THREADS=${THREADS:-2}
REF="$BUILD/reference/neumip-reference"
[ -x "$REF" ] || { echo "make-datasets: $REF not built (cmake --build $BUILD --target neumip-reference)" >&2; exit 1; }

dataset() {  # NAME SOURCE [OPTION...]: one seeded, documented command per dataset
    # Written beside the final folder and moved in place when complete, so a reader never sees
    # a half-written dataset.
    rm -rf "datasets/$1.partial"
    "$REF" dataset "sources/$2.json" --out "datasets/$1.partial" \
        --resolution 256 --pairs 200 --validation 40 --spp 16 --bounces 1 --seed 1 --threads "$THREADS" "${@:3}"
    rm -rf "datasets/$1"
    mv "datasets/$1.partial" "datasets/$1"
}

materials=("$@")
[ ${#materials[@]} -gt 0 ] || materials=(cliff specular wool wool_twisted)
for m in "${materials[@]}"; do
    if [ "$m" = wool_twisted_wide ]; then dataset "$m" wool_twisted --max-disk-radius 0.99; continue; fi
    [ -f "sources/$m.json" ] || { echo "make-datasets: no source sources/$m.json" >&2; exit 1; }
    dataset "$m" "$m"
done
