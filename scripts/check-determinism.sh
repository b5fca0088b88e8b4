#!/usr/bin/env bash
# Renders the golden scene several ways and compares the files byte for byte: two runs, llvmpipe
# with 1 and 2 threads, OSMesa and EGL. Prints one line per comparison and exits non-zero on any
# difference.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d)
render() {  # name, env..., backend
  local name=$1 backend=$2; shift 2
  mkdir -p "$out/$name"
  sed "s#\"images/#\"$out/$name/#g; s#\"test.neumip\"#\"$PWD/tests/goldens/test.neumip\"#" tests/goldens/goldens.json > "$out/$name/scene.json"
  env "$@" "${NEUMIP_CAPTURE:-build/app/neumip-capture}" --backend "$backend" "$out/$name/scene.json" > /dev/null
}
render run1 osmesa LP_NUM_THREADS=2
render run2 osmesa LP_NUM_THREADS=2
render threads1 osmesa LP_NUM_THREADS=1
render egl egl LP_NUM_THREADS=2
status=0
for other in run2 threads1 egl; do
  if diff -rq -x scene.json "$out/run1" "$out/$other" > /dev/null; then
    echo "identical: osmesa run 1 vs $other ($(ls "$out/run1"/*.png | wc -l) images)"
  else
    echo "DIFFERENT: osmesa run 1 vs $other"; status=1
  fi
done
rm -rf "$out"
exit $status
