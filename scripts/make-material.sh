#!/usr/bin/env bash
# One command from a material source to a trained material with a card (docs/make-material.md):
#
#   scripts/make-material.sh SOURCE.json [--minutes M] [--name NAME] [--buffers K] [--mirror F] [--quick]
#
#   --minutes M  training-time budget (default 10; --quick: 1)
#   --name NAME  material name (default: the source's "name", else the file's stem)
#   --buffers K  query buffers per level of the dataset (default 128; --quick: 32)
#   --mirror F   mirror-sample that share of the query buffers (0 .. 1, default 0; 0.5 for a glossy
#                source with a sharp highlight: docs/training.md, "Mirror-sampled queries")
#
#   1. dataset   neumip-reference dataset (query kind where the tool has it) -> datasets/NAME
#   2. training  neumip-train, a time budget of M minutes (default 10)        -> materials/NAME.neumip
#   3. card      scripts/make_card.py: reference | NeuMIP on a held-out pair at levels 0, 2, 4
#                                                                             -> materials/NAME.neumip/card.{md,png}
#
# --quick: a tiny smoke run (64² texels, 6 levels, 32 query buffers or 32 pairs, 8 held-out pairs,
# 4 paths per pixel, 1 minute of training), written under out/quick/ (git-ignored) instead of
# datasets/ and materials/.
# An existing dataset of the same name made with the same settings is reused (delete it to render
# it again); the material is trained anew each time.
#
# Environment: BUILD_REF (default build-ref: reference/neumip-reference), BUILD_TRAIN (default
# build-train: train/neumip-train), BUILD (default build-gl: app/neumip-capture), THREADS (dataset
# rendering threads, default 2; training always uses 1, docs/training.md "Speed").
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit "${1:-0}"; }
fail() { echo "make-material: $*" >&2; exit 1; }

SOURCE="" NAME="" MINUTES="" QUICK=0 BUFFERS="" MIRROR=0
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) [ $# -ge 2 ] || fail "--minutes needs a value"; MINUTES=$2; shift 2 ;;
    --name) [ $# -ge 2 ] || fail "--name needs a value"; NAME=$2; shift 2 ;;
    --buffers) [ $# -ge 2 ] || fail "--buffers needs a value"; BUFFERS=$2; shift 2 ;;
    --mirror) [ $# -ge 2 ] || fail "--mirror needs a value"; MIRROR=$2; shift 2 ;;
    --quick) QUICK=1; shift ;;
    -h|--help) usage 0 ;;
    -*) echo "make-material: unknown option $1" >&2; usage 2 ;;
    *) [ -z "$SOURCE" ] || fail "one source only (got $SOURCE and $1)"; SOURCE=$1; shift ;;
  esac
done
[ -n "$SOURCE" ] || usage 2
[ -f "$SOURCE" ] || fail "no source file $SOURCE"
[ -z "$MINUTES" ] || [[ "$MINUTES" =~ ^[0-9]+([.][0-9]+)?$ ]] || fail "--minutes must be a number of minutes, got $MINUTES"
[ -z "$BUFFERS" ] || [[ "$BUFFERS" =~ ^[1-9][0-9]*$ ]] || fail "--buffers must be a positive integer, got $BUFFERS"
[[ "$MIRROR" =~ ^(0([.][0-9]+)?|1([.]0*)?|[.][0-9]+)$ ]] || fail "--mirror must be a share from 0 to 1, got $MIRROR"

BUILD_REF=${BUILD_REF:-build-ref}
BUILD_TRAIN=${BUILD_TRAIN:-build-train}
BUILD=${BUILD:-build-gl}
THREADS=${THREADS:-2}
PY=/usr/bin/python3
REF="$BUILD_REF/reference/neumip-reference"
TRAIN="$BUILD_TRAIN/train/neumip-train"
CAPTURE="$BUILD/app/neumip-capture"
[ -x "$REF" ] || fail "$REF not built: cmake -S . -B $BUILD_REF -DCMAKE_BUILD_TYPE=Release -DNEUMIP_BUILD_TRAINER=OFF && cmake --build $BUILD_REF -j2 --target neumip-reference"
[ -x "$TRAIN" ] || fail "$TRAIN not built: cmake -S . -B $BUILD_TRAIN -DCMAKE_BUILD_TYPE=Release -DNEUMIP_BUILD_REFERENCE=OFF && cmake --build $BUILD_TRAIN -j2 --target neumip-train"
[ -x "$CAPTURE" ] || fail "$CAPTURE not built: cmake -S . -B $BUILD -DCMAKE_BUILD_TYPE=Release && cmake --build $BUILD -j2 --target neumip-capture"

# The material's name: --name, else the source's "name", else the file's stem.
if [ -z "$NAME" ]; then
  NAME=$("$PY" -c 'import json, os, sys
s = json.load(open(sys.argv[1]))
print(s.get("name") or os.path.splitext(os.path.basename(sys.argv[1]))[0])' "$SOURCE") \
    || fail "$SOURCE: not a JSON object"
fi
[[ "$NAME" =~ ^[A-Za-z0-9_.-]+$ ]] || fail "material name '$NAME' must be letters, digits, _ . -"

if [ "$QUICK" = 1 ]; then
  ROOT=out/quick; RES=64; LEVELS=6; SPP=4; VALIDATION=8; PAIRS=32; BUFFERS=${BUFFERS:-32}
  MINUTES=${MINUTES:-1}
else
  ROOT=.; RES=256; LEVELS=8; SPP=12; VALIDATION=40; PAIRS=200; BUFFERS=${BUFFERS:-128}
  MINUTES=${MINUTES:-10}
fi
DATASET="$ROOT/datasets/$NAME"
MATERIAL="$ROOT/materials/$NAME.neumip"
WORK="out/make-material/$NAME"   # log and checkpoint
[ "$QUICK" = 0 ] || WORK+=-quick
mkdir -p "$ROOT/datasets" "$ROOT/materials" "$WORK"

step=""
trap 'status=$?; [ $status -eq 0 ] || echo "make-material: FAILED at $step (status $status); nothing after it ran" >&2' EXIT
run() {  # prints the command, then runs it; set -e stops the script on failure
  printf '+'; printf ' %q' "$@"; printf '\n'
  "$@"
}
elapsed() { echo $(( $(date +%s) - $1 )); }

# 1. Dataset.
step="the dataset ($DATASET)"
t0=$(date +%s)
if [ -f "$DATASET/dataset.json" ]; then
  # Reused only if it was made with this run's settings.
  "$PY" - "$DATASET/dataset.json" "$RES" "$SPP" "$LEVELS" "$BUFFERS" "$MIRROR" <<'PYEOF' || fail "$DATASET was made with other settings: delete it (rm -r $DATASET) or pick another --name"
import json, sys
d = json.load(open(sys.argv[1]))
want = {"resolution": int(sys.argv[2]), "spp": int(sys.argv[3])}
if d.get("kind") == "queries":
    want.update(levels=int(sys.argv[4]), buffers=int(sys.argv[5]))
    if float(sys.argv[6]) > 0 or "mirror_fraction" in d:
        want.update(mirror_fraction=float(sys.argv[6]))
bad = {k: (d.get(k), v) for k, v in want.items() if d.get(k) != v}
for k, (have, v) in bad.items():
    print(f"make-material: {sys.argv[1]}: {k} is {have}, this run wants {v}", file=sys.stderr)
sys.exit(1 if bad else 0)
PYEOF
  echo "== dataset: $DATASET exists with these settings, reused (delete it to render it again)"
else
  if "$REF" dataset --help 2>&1 | grep -q -- '--kind'; then
    KIND_ARGS=(--kind queries --buffers "$BUFFERS" --held-out-buffers "$VALIDATION" --levels "$LEVELS" --validation "$VALIDATION")
    [ "$MIRROR" = 0 ] || KIND_ARGS+=(--mirror-fraction "$MIRROR")
  else
    [ "$MIRROR" = 0 ] || fail "--mirror needs a query dataset, which this $REF cannot write"
    KIND_ARGS=(--pairs "$PAIRS" --validation "$VALIDATION")
  fi
  echo "== dataset: $SOURCE -> $DATASET"
  # Rendered into NAME.partial and renamed when complete: a half-written dataset never has the
  # final name (the query kind's writer does the same itself; this covers the image kind too).
  rm -rf "$DATASET.partial"
  run "$REF" dataset "$SOURCE" --out "$DATASET.partial" --resolution "$RES" --spp "$SPP" --bounces 1 \
      --seed 1 --threads "$THREADS" --no-progress "${KIND_ARGS[@]}"
  [ -f "$DATASET.partial/dataset.json" ] || fail "the dataset tool ended without writing $DATASET.partial/dataset.json"
  rm -rf "$DATASET"
  mv "$DATASET.partial" "$DATASET"
fi
DATASET_S=$(elapsed "$t0")

# 2. Training.
step="training ($MATERIAL)"
t0=$(date +%s)
TRAIN_ARGS=(--seed 1 --threads 1 --levels "$LEVELS" --iterations 10000000 --max-minutes "$MINUTES")
HELP=$("$TRAIN" --help 2>&1 || true)
LOSS=l1
if grep -q -- '--loss.*log' <<<"$HELP"; then LOSS=log; fi
TRAIN_ARGS+=(--loss "$LOSS")
if grep -q -- '--cosine-factored' <<<"$HELP"; then TRAIN_ARGS+=(--cosine-factored); fi
# The rest of the shipped recipe (docs/training.md): the pyramid curriculum, level sampling.
if grep -q -- '--pyramid-curriculum' <<<"$HELP"; then TRAIN_ARGS+=(--pyramid-curriculum); fi
if grep -q -- '--level-decay' <<<"$HELP"; then TRAIN_ARGS+=(--level-decay 1); fi
if grep -q -- '--offset-hidden' <<<"$HELP"; then TRAIN_ARGS+=(--offset-hidden 16); fi
TRAIN_ARGS+=(--hidden 32)  # the shipped decoder width (docs/training.md, "Network width")
# The half vector as a third decoder input, as every shipped material has it (docs/training.md,
# "Half vector, measured again"), and the light read of the shipped materials that are not glossy
# ("The light read": the glossy specular lost with it, so a mirror-sampled source goes without).
if grep -q -- '--decoder-inputs' <<<"$HELP"; then TRAIN_ARGS+=(--decoder-inputs wi wo half); fi
if grep -q -- '--light-read' <<<"$HELP" && [ "$MIRROR" = 0 ]; then TRAIN_ARGS+=(--light-read 0.5); fi
# A height field's offset marches the view ray over a surface depth of up to 1.2 times its height
# scale, as the three shipped height fields do (docs/training.md, "The offset march": held-out
# level 0 +1.6 to +5.4 dB); other sources (the weaves) keep the one-step depth.
MARCH_DEPTH=$("$PY" -c 'import json, sys
s = json.load(open(sys.argv[1]))
h = s.get("height_scale")  # the height-field kinds have one, the weaves do not
print(f"{min(1.2 * float(h), 1.0):.4g}" if isinstance(h, (int, float)) and h > 0 else "")' "$SOURCE")
if grep -q -- '--march' <<<"$HELP" && [ -n "$MARCH_DEPTH" ]; then TRAIN_ARGS+=(--march 8 "$MARCH_DEPTH" --min-cos 0.15); fi
DESCRIPTION=$("$PY" -c 'import json, sys; print(json.load(open(sys.argv[1])).get("description", ""))' "$SOURCE")
[ -n "$DESCRIPTION" ] && TRAIN_ARGS+=(--description "$DESCRIPTION")
echo "== training: $DATASET -> $MATERIAL ($MINUTES min budget)"
rm -rf "$MATERIAL" "$WORK/train.ckpt" "$WORK/train.csv"
run "$TRAIN" "$DATASET" --out "$MATERIAL" --name "$NAME" "${TRAIN_ARGS[@]}" \
    --log "$WORK/train.csv" --checkpoint "$WORK/train.ckpt"
[ -f "$MATERIAL/material.json" ] || fail "the trainer ended without writing $MATERIAL/material.json"
cp "$WORK/train.csv" "$MATERIAL/training.csv"
run "$PY" scripts/plot_training.py "$MATERIAL/training.csv" "$MATERIAL/training.png"
TRAIN_S=$(elapsed "$t0")

# 3. Card.
step="the card ($MATERIAL/card.md)"
t0=$(date +%s)
echo "== card: $MATERIAL/card.png, card.md"
export BUILD; run "$PY" scripts/make_card.py "$MATERIAL" "$DATASET"
CARD_S=$(elapsed "$t0")

step=""
echo "== done: dataset ${DATASET_S} s, training ${TRAIN_S} s, card ${CARD_S} s"
echo "   dataset:  $DATASET/dataset.json"
echo "   material: $MATERIAL/material.json (training log $MATERIAL/training.csv, plot training.png)"
echo "   card:     $MATERIAL/card.md, $MATERIAL/card.png"
