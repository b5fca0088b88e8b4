#!/bin/sh
# Measures neumip-view's first-frame time and ms/frame under Xvfb (docs/viewer.md, "Timings").
# usage: tests/viewer/measure_viewer.sh BUILD_DIR MATERIAL [RUNS]
# RUNS runs with Mesa's shader cache disabled (cold), then RUNS with it enabled (warm); prints
# each run's report and the medians, with the load average the runs saw.
set -eu
build=$1 material=$2 runs=${3:-5}
log=$(mktemp)
for cache in cold warm; do
    disable=false
    [ $cache = cold ] && disable=true
    for i in $(seq "$runs"); do
        load=$(cut -d' ' -f1 /proc/loadavg)
        out=$(MESA_SHADER_CACHE_DISABLE=$disable xvfb-run -a -s '-screen 0 1280x1024x24' \
              "$build/app/neumip-view" "$material" --frames 30 --no-vsync 2>&1 | grep -v '^neumip-view: glfw' | tr '\n' ' ')
        echo "$cache run $i (load $load): $out" | tee -a "$log"
    done
done
median() {  # median of the numbers on stdin
    sort -n | awk '{v[NR] = $1} END {print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'
}
field() {  # $1: cold or warm, $2: a sed expression picking the number out of a report
    grep "^$1 run" "$log" | sed -n "$2" | median
}
for cache in cold warm; do
    echo "$cache medians over $runs runs:" \
         "first frame $(field $cache 's/.*first frame \([0-9]*\) ms.*/\1/p') ms," \
         "process start to viewer $(field $cache 's/.*process start to viewer \([0-9]*\) ms.*/\1/p') ms," \
         "window with note $(field $cache 's/.*note at \([0-9]*\) ms.*/\1/p') ms," \
         "first draw with compile $(field $cache 's/.*and compile \([0-9]*\) ms.*/\1/p') ms," \
         "material pass $(field $cache 's/.*material pass \([0-9.]*\) ms.*/\1/p') ms," \
         "between frames $(field $cache 's/.* \([0-9.]*\) ms between frames.*/\1/p') ms," \
         "load $(field $cache 's/.*(load \([0-9.]*\)).*/\1/p')"
done
rm -f "$log"
