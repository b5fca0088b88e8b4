#!/bin/sh
# Frame time against network width (docs/rendering.md, "Network width"): neumip-bench at 512² on
# a material of each width, alternating, ROUNDS times, so that machine noise hits them alike.
# Width (decoder/offset) 25/25: materials/variants/wool_twisted_c7h25, 48/16: the shipped
# wool_twisted, 16/16: materials/variants/wool_twisted_h16; 20/16, 32/16 and 48/16 synthetic: the
# synthetic test material at the shipped sizes (256², 8 levels, 7 channels) with these widths,
# written by neumip-make-test-material (the frame depends on the sizes, not on the weights).
# usage: scripts/bench-widths.sh [BUILD_DIR] [ROUNDS]   (defaults: build, 2)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
rounds=${2:-2}
bench="$build/app/neumip-bench"
[ -x "$bench" ] || { echo "bench-widths: $bench not built" >&2; exit 1; }
synthetic="$build/bench-materials"
mkdir -p "$synthetic"
for widths in 20/16 32/16 48/16; do
    "$build/app/neumip-make-test-material" --resolution 256 --levels 8 --hidden "${widths%/*}" --offset-hidden "${widths#*/}" \
        "$synthetic/synthetic_${widths%/*}_${widths#*/}.neumip"
done
printf '%-6s %-14s %12s %12s %12s %12s\n' round width "plane full" "sphere full" "bare" "trivial"
for round in $(seq "$rounds"); do
    for spec in 25/25:variants/wool_twisted_c7h25 48/16:wool_twisted 16/16:variants/wool_twisted_h16 \
                "20/16:synthetic" "32/16:synthetic" "48/16:synthetic"; do
        width=${spec%%:*} material="$root/materials/${spec#*:}.neumip"
        [ "${spec#*:}" != synthetic ] || material="$synthetic/synthetic_${width%/*}_${width#*/}.neumip" width="$width synth."
        "$bench" --backend osmesa --sizes 512 --frames 15 --material "$material" | awk -v r="$round" -v w="$width" '
            / 512² full / && /^plane/  { plane = $(NF-2) }
            / 512² full / && /^sphere/ { sphere = $(NF-2) }
            /^bare networks 512²/      { bare = $(NF-2) }
            /^plane 512² trivial/      { trivial = $(NF-2) }
            END { printf "%-6s %-14s %12s %12s %12s %12s\n", r, w, plane, sphere, bare, trivial }'
    done
done
echo "(median wall ms per frame at 512², llvmpipe through OSMesa; load average $(cut -d' ' -f1-3 /proc/loadavg))"
