#!/usr/bin/env bash
# A/B of two builds of the trainer on the shipped command of each material: the command stored in
# materials/NAME.neumip/material.json (training.command) runs once with each build, side by side,
# one thread each, same data, seed and budget; then the per-level table of their held-out PSNR.
# For a change to the trainer's code that should not change what a step computes (speed), so the
# question is what the steps it saves are worth in a time-bound run.
#
#   scripts/ab-trainers.sh BUILD_A BUILD_B MINUTES MATERIAL [MATERIAL ...]
#
# BUILD_A, BUILD_B: build folders holding train/neumip-train (e.g. a worktree of the previous
# commit built with `cmake --build build --target neumip-train`). Materials run one after another.
# Results: out/ab-trainers/NAME_a.neumip and NAME_b.neumip (log .csv and console .log beside).
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 4 ] || { echo "usage: $0 BUILD_A BUILD_B MINUTES MATERIAL [MATERIAL ...]" >&2; exit 2; }
builds=("$1" "$2"); minutes=$3; shift 3
for b in "${builds[@]}"; do
    [ -x "$b/train/neumip-train" ] || { echo "$0: $b/train/neumip-train is not an executable" >&2; exit 2; }
done
mkdir -p out/ab-trainers

run_arm() {  # MATERIAL ARM(a|b) BUILD
    local material=$1 arm=$2 build=$3 out="out/ab-trainers/$1_$2"
    # The shipped command, with this build's binary, this budget and outputs under out/.
    local cmd
    cmd=$(/usr/bin/python3 - "materials/$material.neumip/material.json" "$build" "$minutes" "$out" <<'EOF'
import json, shlex, sys
manifest, build, minutes, out = sys.argv[1:]
args = shlex.split(json.load(open(manifest))["training"]["command"])
args[0] = build + "/train/neumip-train"
replace = {"--out": out + ".neumip", "--log": out + ".csv", "--checkpoint": out + ".ckpt", "--max-minutes": minutes}
for i, a in enumerate(args[:-1]):
    if a in replace:
        args[i + 1] = replace[a]
print(shlex.join(args))
EOF
)
    rm -rf "$out.neumip" "$out.ckpt"
    echo "+ $cmd"
    eval "$cmd" > "$out.log" 2>&1
}

status=0
folders=()
for material in "$@"; do
    [ -f "materials/$material.neumip/material.json" ] || { echo "$0: no materials/$material.neumip" >&2; exit 2; }
    run_arm "$material" a "${builds[0]}" & pa=$!
    run_arm "$material" b "${builds[1]}" & pb=$!
    wait $pa || status=1
    wait $pb || status=1
    folders+=("out/ab-trainers/${material}_a.neumip" "out/ab-trainers/${material}_b.neumip")
done
/usr/bin/python3 scripts/plot_training.py --table "${folders[@]}"
exit $status
