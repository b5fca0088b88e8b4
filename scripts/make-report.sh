#!/bin/sh
# Builds and runs neumip-report: report/report.md, report/results.csv, report/error_vs_time.png
# (docs/report.md). Reference renders are cached in report/cache/ (git-ignored) under a hash of
# their inputs, so a rerun renders only what changed. Extra arguments go to neumip-report.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${NEUMIP_REPORT_BUILD:-$root/build-report}
cd "$root"
start=$(date +%s)
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DNEUMIP_BUILD_TRAINER=OFF
fi
cmake --build "$build" -j2 --target neumip-report neumip-reference
"$build/report/neumip-report" "$@"
/usr/bin/python3 report/plot.py report/results.csv report/error_vs_time.png
end=$(date +%s)
printf '\n`scripts/make-report.sh` took %d s in all on this run (build, references, renders, timing, plot).\n' $((end - start)) >> report/report.md
echo "make-report: $((end - start)) s"
