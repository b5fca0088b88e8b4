#!/bin/sh
# Frame time of the light read (docs/training.md, "The light read"): neumip-bench at 512² on each
# material's file at REV (before its light read) and the file now, alternating, ROUNDS times, so
# that machine noise hits them alike. Prints the median wall ms of the full plane and sphere.
# usage: scripts/bench-light-read.sh REV [BUILD_DIR] [ROUNDS] [MATERIAL ...]
#        (defaults: build, 3, wool_twisted wool; the light read came in after fd2ec3c, cobbles'
#        three reads along the ray after 6a2fcab)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
[ $# -ge 1 ] || { echo "usage: $0 REV [BUILD_DIR] [ROUNDS] [MATERIAL ...]" >&2; exit 2; }
rev=$1
build=${2:-$root/build}
rounds=${3:-3}
shift $(($# < 3 ? $# : 3))
materials=${*:-wool_twisted wool}
bench="$build/app/neumip-bench"
[ -x "$bench" ] || { echo "bench-light-read: $bench not built" >&2; exit 1; }
before=$(mktemp -d /tmp/neumip-bench-light-read.XXXXXX)
trap 'rm -rf "$before"' EXIT
for m in $materials; do git -C "$root" archive "$rev" "materials/$m.neumip" | tar -x -C "$before"; done
printf '%-6s %-14s %-7s %12s %12s\n' round material file "plane full" "sphere full"
for round in $(seq "$rounds"); do
    for m in $materials; do
        for which in before now; do
            file="$root/materials/$m.neumip"
            [ "$which" = now ] || file="$before/materials/$m.neumip"
            "$bench" --backend osmesa --sizes 512 --frames 15 --material "$file" | awk -v r="$round" -v m="$m" -v w="$which" '
                /^plane 512² full / && !/two passes/ { plane = $(NF-2) }
                /^sphere 512² full /                 { sphere = $(NF-2) }
                END { printf "%-6s %-14s %-7s %12s %12s\n", r, m, w, plane, sphere }'
        done
    done
done
