#!/usr/bin/env bash
# Trains the shipped materials from the reference datasets, one after another, each by one
# seeded command (docs/training.md). The commands are printed before they run.
#
#   scripts/train-materials.sh [NAME ...]     default: the six shipped materials
#   scripts/train-materials.sh variants       the report's size variants (materials/variants/)
#
# Environment: BUILD (build folder holding train/neumip-train, default build-train), THREADS
# (default 1: measured faster than 2 on this machine, docs/training.md), PARALLEL=1 (train all
# at once, one thread each, each with its log in out/train-NAME.log: every run then gets the
# same share, and the budgets are training-time budgets; JOBS=N: at most N at a time, the next
# starting when one ends; the shipped materials are trained without it, one after another:
# alone on this machine a 20-minute run makes ~2x the steps of three at a time,
# docs/training.md "Shipped materials"), HIDDEN (network
# width, default 32; specular 25), OFFSET_HIDDEN (the offset network's width, default 16;
# specular 25), RECIPE (default "--loss log --cosine-factored --pyramid-curriculum --level-decay 1
# --decoder-inputs wi wo half"), MINUTES_ALL (one budget for all).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build-train}
THREADS=${THREADS:-1}
# Training processes per material (neumip-train --workers): the same steps, computed on WORKERS cores.
WORKERS=${WORKERS:-1}
TRAIN="$BUILD/train/neumip-train"

# The shipped configuration: 256² pyramid, 8 levels, 7 channels, 4 x HIDDEN networks, and the
# recipe the A/B of docs/training.md ("Recipe A/B") chose: query datasets (NAME_q), the
# log-space loss, the cosine factored out of the decoder, the blur curriculum on every pyramid
# level, level sampling P(s) ~ 2^-s ("Level sampling"); specular on its mirror-sampled query
# dataset (NAME_qm, "Mirror-sampled queries"), wool on its query dataset with grazing buffers
# (NAME_qg, "Grazing buffers"). Decoder width 32 (docs/training.md, "Network width"): +0.5 to
# +0.9 dB at level 0 over width 20 on wool_twisted and cliff with this recipe, more than the
# 0.3 dB a narrower default may lose, for 2.3x the decoder's multiply-adds. specular keeps 25:
# at 32 it made the same level 0 (12.23 against 12.21 dB) and a lower mean (13.45 against 13.86),
# and with the current recipe 15.96 against 16.12 dB, mean 14.80 against 15.84 (docs/training.md,
# "Direction scale").
HIDDEN=${HIDDEN:-32}
# The offset network is 16 wide (docs/training.md, "Offset network width"): within 0.3 dB of 20
# at levels 0-3 on wool_twisted and cliff, for 67 % of its multiply-adds.
OFFSET_HIDDEN=${OFFSET_HIDDEN:-16}
COMMON="--resolution 256 --base-radius 0.5 --levels 8 --seed 1 --threads $THREADS --workers $WORKERS"
COMMON+=" --iterations 1000000 --batch 16384 --lr 3e-3 --final-lr 3e-4"
# The half vector as a third decoder input (docs/training.md, "Half vector, measured again").
RECIPE=${RECIPE:---loss log --cosine-factored --pyramid-curriculum --level-decay 1 --decoder-inputs wi wo half}

# 256 query buffers per level (docs/training.md, "Query buffers per level"; specular: "Mirror-sampled
# queries at K = 256"). specular trains on its mirror-sampled query dataset (docs/training.md,
# "Mirror-sampled queries").
declare -A DATASET=([cliff]=cliff_q_k256 [specular]=specular_qm_k256 [wool]=wool_qg_k256 [wool_twisted]=wool_twisted_q_k256
                    [wool_twisted_nooffset]=wool_twisted_q_k256 [cobbles]=cobbles_q_k256)
# wool reads its offset twice (--offset-steps 2: docs/training.md, "Offset steps"): +0.80 dB at
# level 0 in a 20-minute A/B (cliff and specular did too, before the march replaced the steps).
# wool_twisted's retrain with two steps measured below its shipped file and was not shipped.
# specular, wool_twisted and its twin bake the curriculum's last pyramid blur into the levels
# (--bake-pyramid-blur: docs/training.md, "The curriculum's last step"): specular +1.43 dB at
# level 0 in its A/B, and the retrains of specular and wool_twisted with it beat their shipped
# files (19.67 against 19.44, 21.96 against 21.78 dB); cliff's retrain with it did not (25.81
# against 25.82, its plane views -0.27 dB) nor wool's (26.06 against 26.64), so they drop the blur.
BAKE=--bake-pyramid-blur
# cliff, cobbles, wool and wool_twisted read the pyramid a second time on the shadow ray
# (--light-read 0.5: docs/training.md, "The light read"): held-out level 0 +0.15, -0.04, +0.17 and
# +0.41 dB, the report's plane views +0.43 to +0.51 dB, its 12° lights +1 to +2.6 dB. The twin has
# no offset to follow; specular's A/B with it lost
# 0.82 dB at level 0.
LIGHT="--light-read 0.5"
# cobbles reads it three times along the ray (docs/training.md, "Three light reads along the
# shadow ray"): held-out mean +0.51 dB, the report's plane views +0.48, outside the old disk +0.54
# against one read; cliff was level with it (plane +0.01 dB) and keeps one.
LIGHT3="--light-read 0.25 0.5 1"
# The offset march over a surface depth of up to D periods, about each height field's depth
# (docs/training.md, "The offset march"); it replaces the fixed-point steps. Against the shipped
# files with steps, held-out level 0: cliff +2.83 dB, specular +1.57, cobbles +5.38; wool lost
# (-0.09 dB at level 0, its plane views -0.67) and keeps its two steps. Sixteen samples in place
# of eight: held-out level 0 cobbles +1.09 dB, cliff +0.75 ("Sixteen march samples"). wool_twisted
# marches 32 samples over 0.5 of its 0.77 periods ("More march samples on the weaves"): held-out
# level 0 +2.67 dB over one fixed-point step, plane views +1.61, twin MSE ratio 1.66 -> 2.40;
# wool lost with 24 (plane -1.03 dB), cobbles with 24 (level 0 -6.7 dB).
march() { echo "--march $1 $2 --min-cos 0.15"; }  # N samples, depth D
declare -A EXTRA=([cliff]="$RECIPE $LIGHT $(march 16 0.18)" [specular]="$RECIPE $BAKE $(march 8 0.05)" [wool]="$RECIPE --offset-steps 2 $LIGHT"
                  [wool_twisted]="$RECIPE $BAKE $LIGHT $(march 32 0.5)" [wool_twisted_nooffset]="$RECIPE --no-offset $BAKE" [cobbles]="$RECIPE $LIGHT3 $(march 16 0.06)")
# cliff, wool_twisted, its twin and cobbles have a 48-wide decoder (the offset network stays 16
# wide; docs/training.md, "Decoder width 48" and "Shipped materials"): in the A/B cliff and
# wool_twisted gained 0.43 / 0.46 dB at level 0, and the retrains beat the 32-wide files on the
# report's plane views (cliff +0.24, wool_twisted +0.65, cobbles +0.49 dB). wool lost 1.15 dB at
# 48 (it overfits) and specular's retrain at 48 made 17.07 dB at level 0 where three runs of its
# shipped command made 19.46-19.97, so they keep 32 and 25.
declare -A WIDTH=([specular]=25 [cobbles]=48 [cliff]=48 [wool_twisted]=48 [wool_twisted_nooffset]=48)
declare -A OFFSET_WIDTH=([specular]=25)
# Training-time budget in minutes (MINUTES overrides all).
declare -A MINUTES=([cliff]=20 [specular]=20 [wool]=20 [wool_twisted]=20 [wool_twisted_nooffset]=20 [cobbles]=20)
if [ -n "${MINUTES_ALL:-}" ]; then for k in "${!MINUTES[@]}"; do MINUTES[$k]=$MINUTES_ALL; done; fi
declare -A OUTDIR=()

# Size variants of wool_twisted for the report's error-against-time plot (docs/report.md): the
# same data, seed and budget, one size changed. Each variant's width is both networks' width.
# The variants are 25 wide unless named otherwise (the width they were made with); wool_twisted_c7h25
# is the width-25 control trained under the same machine load as the
# others (a time-bound run's step count depends on the load).
# wool_twisted_wide has the shipped sizes too, trained on directions down to 8° above the horizon
# (dataset wool_twisted_wide, scripts/make-datasets.sh) instead of 18°.
VARIANTS=(wool_twisted_h16 wool_twisted_h48 wool_twisted_c4 wool_twisted_c12 wool_twisted_c7h25 wool_twisted_wide)
declare -A VARIANT_WIDTH=([wool_twisted_h16]=16 [wool_twisted_h48]=48)
declare -A CHANNELS=([wool_twisted_c4]=4 [wool_twisted_c12]=12)
for v in "${VARIANTS[@]}"; do
  WIDTH[$v]=${VARIANT_WIDTH[$v]:-25}; OFFSET_WIDTH[$v]=${WIDTH[$v]}
  DATASET[$v]=wool_twisted; EXTRA[$v]=""; MINUTES[$v]=10; OUTDIR[$v]=materials/variants
done
DATASET[wool_twisted_wide]=wool_twisted_wide
declare -A DESCRIPTION=(
  [cliff]="Layered cliff rock heightfield, trained from the reference renderer (full NeuMIP model)"
  [specular]="Smooth bumps of polished copper (full NeuMIP model)"
  [wool]="Plain weave of straight red and cream yarns (full NeuMIP model)"
  [wool_twisted]="Plain weave of three-ply twisted yarns: deep relief and parallax (full NeuMIP model)"
  [wool_twisted_nooffset]="Twisted-yarn weave without the neural offset (the paper's baseline neural MBTF)"
  [cobbles]="Rounded cobblestones in sandy mortar joints: 5x5 stones per period (periodic Voronoi cells), five stone colours, 256² heightfield, made by scripts/make_heightfield_source.py --seed 3"
  [wool_twisted_h16]="wool_twisted with 16-wide networks (report size variant)"
  [wool_twisted_h48]="wool_twisted with 48-wide networks (report size variant)"
  [wool_twisted_c4]="wool_twisted with 4 latent channels (report size variant)"
  [wool_twisted_c12]="wool_twisted with 12 latent channels (report size variant)"
  [wool_twisted_c7h25]="wool_twisted retrained with the shipped sizes beside the size variants (control)"
  [wool_twisted_wide]="wool_twisted trained on directions down to 8 degrees above the horizon (report variant)")

names=("$@")
[ ${#names[@]} -gt 0 ] || names=(cliff specular wool wool_twisted wool_twisted_nooffset cobbles)
[ "${names[*]}" != variants ] || names=("${VARIANTS[@]}")
mkdir -p docs/training "$BUILD/checkpoints" materials/variants out
train_one() {  # NAME
  local name=$1 out="${OUTDIR[$1]:-materials}/$1.neumip"
  local cmd=("$TRAIN" "datasets/${DATASET[$name]}" --out "$out" --name "$name"
       --description "${DESCRIPTION[$name]}" $COMMON --hidden "${WIDTH[$name]:-$HIDDEN}" --offset-hidden "${OFFSET_WIDTH[$name]:-$OFFSET_HIDDEN}" --channels "${CHANNELS[$name]:-7}" --max-minutes "${MINUTES[$name]}" ${EXTRA[$name]}
       --log "docs/training/$name.csv" --checkpoint "$BUILD/checkpoints/$name.ckpt")
  echo "+ ${cmd[*]}"
  "${cmd[@]}"
  /usr/bin/python3 scripts/plot_training.py "docs/training/$name.csv" "docs/training/$name.png" --title "$name"
}
for name in "${names[@]}"; do
  [ -n "${DATASET[$name]+x}" ] || { echo "unknown material $name" >&2; exit 2; }
done
if [ -n "${PARALLEL:-}" ]; then
  status=0
  reap() { local rc=0; wait -n || rc=$?; [ $rc -eq 0 ] || [ $rc -eq 127 ] || status=1; }  # 127: none was left
  for name in "${names[@]}"; do
    if [ -n "${JOBS:-}" ] && [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; then reap; fi
    train_one "$name" > "out/train-$name.log" 2>&1 &
  done
  while [ "$(jobs -rp | wc -l)" -gt 0 ]; do reap; done
  for name in "${names[@]}"; do grep -v '^\[' "out/train-$name.log" | tail -2; done
  exit $status
fi
for name in "${names[@]}"; do train_one "$name"; done
