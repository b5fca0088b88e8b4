#!/bin/sh
# The viewer's interaction benchmark (docs/viewer.md, "Interaction benchmark"): replays
# scenes/viewer/interaction.json in neumip-view at 1200x720 under Xvfb (vsync off) and prints each
# run's per-phase frame times. The first run starts with an empty Mesa shader cache of its own
# (cold: every program compiles from scratch) and so fills it; the next RUNS runs use it (warm).
# usage: scripts/bench-viewer.sh [BUILD_DIR] [RUNS] [VIEWER OPTIONS...]   (defaults: build, 2)
# The frame logs (CSV, one line per frame) stay in the folder printed at the end.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
runs=${2:-2}
shift $(($# < 2 ? $# : 2))
view="$build/app/neumip-view"
[ -x "$view" ] || { echo "bench-viewer: $view not built (cmake --build $build --target neumip-view)" >&2; exit 1; }
command -v xvfb-run >/dev/null || { echo "bench-viewer: xvfb-run not installed (Debian package xvfb)" >&2; exit 1; }
out=$(mktemp -d /tmp/neumip-bench-viewer.XXXXXX)
export MESA_SHADER_CACHE_DIR="$out/shader-cache"
bench() {  # $1: run name; then the viewer options
    echo "== $1 run, load average $(cut -d' ' -f1-3 /proc/loadavg)"
    xvfb-run -a -s '-screen 0 1280x1024x24' "$view" --scene "$root/scenes/viewer/interaction_scene.json" \
        --input-script "$root/scenes/viewer/interaction.json" --no-vsync --frame-log "$out/$1.csv" "$@" \
        >"$out/$1.txt" 2>"$out/$1.log" || { cat "$out/$1.log" >&2; exit 1; }
    cat "$out/$1.txt"
    grep -E 'first frame .* after launch \(|compiled in the background|background compile off' "$out/$1.log" | sed 's/^/  /'
}
bench cold "$@"
for i in $(seq "$runs"); do bench "warm-$i" "$@"; done
echo "frame logs and outputs: $out"
