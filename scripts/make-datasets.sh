#!/usr/bin/env bash
# Makes the training datasets of the shipped materials (docs/reference.md, "Datasets"), into the
# git-ignored datasets/ folder, one seeded command per dataset (each printed before it runs):
#   datasets/NAME_q  query dataset: 128 buffers per level, 8 levels at 256² >> s, 40 held-out pairs,
#                    40 held-out buffers per level (drawn like the uniform buffers, never trained on)
#   datasets/NAME_qm query dataset as NAME_q, half of its ωo mirror-sampled about GGX half vectors of
#                    roughness 0.2 (glossy sources: their highlights get many samples per texel)
#   datasets/NAME_qg query dataset as NAME_q, half of its buffers drawing ωi and ωo uniformly in solid
#                    angle (2.5x as many directions below 20° of elevation)
#   datasets/NAME_qgNN, NAME_qmNN  the same with the fraction 0.NN of the buffers grazing or of the ωo
#                    mirror-sampled (NAME_qg75: three quarters)
#   datasets/NAME    image dataset: 200 training + 40 held-out direction pairs at 256²
#   datasets/NAME_q_kK (or _qg_kK, _qm_kK) a query dataset as above with K buffers per level instead of 128
# both with directions on the projected disk of radius 0.995, SPP paths per pixel of the
# low-discrepancy sampler, one indirect bounce, seed 1. The tool writes DIR.partial and renames
# it to DIR when complete, so a reader never sees a half-written dataset.
#
#   scripts/make-datasets.sh                      # all sixteen: the five the shipped materials train on, then cliff_q cliff ...
#   scripts/make-datasets.sh wool cliff_q         # only these (NAME: image, NAME_q: query dataset)
#   scripts/make-datasets.sh wool_twisted_wide    # the older wool_twisted image dataset, radius 0.99
#   ADD_HELD_OUT=1 scripts/make-datasets.sh cliff_q_k256   # only add the held-out buffers to a query
#                                                 # dataset made before they existed (about 1/7 of its time)
#
# Environment: BUILD (default build-ref) holds bin neumip-reference; THREADS (default 2);
# SPP (default 12); ADD_HELD_OUT (1: the above). The data (dataset.json, image pixels) is the same
# bit for bit for any THREADS.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build-ref}
THREADS=${THREADS:-2}
SPP=${SPP:-12}
REF="$BUILD/reference/neumip-reference"
[ -x "$REF" ] || { echo "make-datasets: $REF not built (cmake --build $BUILD --target neumip-reference)" >&2; exit 1; }

run() {  # prints the command, then runs it
    echo "+ $*" >&2
    "$@"
}

images() {  # NAME SOURCE [OPTION...]
    [ -z "${ADD_HELD_OUT:-}" ] || { echo "make-datasets: $1 is an image dataset; ADD_HELD_OUT is for query datasets" >&2; exit 1; }
    run "$REF" dataset "sources/$2.json" --out "datasets/$1" --kind images \
        --resolution 256 --pairs 200 --validation 40 --max-disk-radius 0.995 \
        --spp "$SPP" --bounces 1 --seed 1 --threads "$THREADS" "${@:3}"
}

queries() {  # NAME SOURCE [OPTION...]
    run "$REF" dataset "sources/$2.json" --out "datasets/$1" --kind queries \
        --resolution 256 --buffers "$buffers" --held-out-buffers 40 --levels 8 --validation 40 --max-disk-radius 0.995 \
        --spp "$SPP" --bounces 1 --seed 1 --threads "$THREADS" ${ADD_HELD_OUT:+--add-held-out} "${@:3}"
}

names=("$@")
# Default: the datasets scripts/train-materials.sh trains the shipped materials on, then the others
# the A/Bs of docs/training.md used.
[ ${#names[@]} -gt 0 ] || names=(cliff_q_k256 specular_qm_k256 wool_qg_k256 wool_twisted_q_k256 cobbles_q_k256
                                 specular_qm cliff_q cliff specular_q specular wool_q wool_qg wool wool_twisted_q wool_twisted cobbles_q)
for name in "${names[@]}"; do
    if [ "$name" = wool_twisted_wide ]; then images "$name" wool_twisted --max-disk-radius 0.99; continue; fi
    base=$name buffers=128
    if [[ $name =~ ^(.*_q([mg][0-9]*)?)_k([0-9]+)$ ]]; then base=${BASH_REMATCH[1]} buffers=${BASH_REMATCH[3]}; fi
    fraction=0.5
    if [[ $base =~ ^(.*_q[mg])([0-9]+)$ ]]; then base=${BASH_REMATCH[1]} fraction=0.${BASH_REMATCH[2]}; fi
    material=${base%_q}; material=${material%_qm}; material=${material%_qg}
    [ -f "sources/$material.json" ] || { echo "make-datasets: no source sources/$material.json" >&2; exit 1; }
    start=$(date +%s)
    if [ "$base" = "${material}_qm" ]; then queries "$name" "$material" --mirror-fraction "$fraction" --mirror-roughness 0.2
    elif [ "$base" = "${material}_qg" ]; then queries "$name" "$material" --grazing-fraction "$fraction"
    elif [ "$base" != "$material" ]; then queries "$name" "$material"
    else images "$name" "$material"; fi
    echo "make-datasets: datasets/$name: $(( $(date +%s) - start )) s" >&2
done
