#!/usr/bin/env bash
# A/B of training recipes at equal training time (docs/training.md, "Recipe A/B"): for each
# material the arms train side by side, one thread each, so they share the machine's load
# equally, from the same seed and the same held-out pairs; then the per-level table of their
# held-out PSNR is printed.
#
#   scripts/ab-recipe.sh MINUTES ARM ARM [ARM ...] [-- MATERIAL ...]   default materials: specular wool_twisted
#
# An arm is a "+"-joined list of recipe options, or "base":
#   queries  the query dataset datasets/NAME_q (per-sample directions; docs/dataset-format.md)
#            instead of the image dataset datasets/NAME
#   mirror   the query dataset with mirror-sampled directions datasets/NAME_qm (--mirror-fraction
#            of scripts/make-datasets.sh; docs/dataset-format.md)
#   grazing  the query dataset with grazing buffers datasets/NAME_qg (--grazing-fraction)
#   grazing75 ... the same with that percentage of grazing buffers, datasets/NAME_qg75
#   mirror75 ... the mirror-sampled query dataset with that percentage of ωo mirror-sampled, datasets/NAME_qm75
#   log      the log-space loss (--loss log) instead of the old one (l1; specular mse+l1)
#   rel      the relative MSE with the prediction's scale (--loss relmse), the log loss's weighting
#            without its bias on noisy targets
#   cos      the cosine factored out of the decoder (--cosine-factored)
#   half     the half vector as a third decoder input (--decoder-inputs wi wo half)
#   pyr      the authors' blur curriculum on every pyramid level (--pyramid-curriculum)
#   lr10 ... the latents' learning rate 10x (or N x) the networks' (--latent-lr-scale N)
#   c12, h16, o12 ...  other latent channels / network widths / offset network width (--offset-hidden)
#   oc8 ...  offset texture channels (--offset-channels)
#   feat     latents started from the source's mesostructure features (--init-features
#            datasets/features/NAME.exr, made by neumip-reference features when missing)
#   l3, ol3 ... linear layers of the decoder / of the offset network (--layers, --offset-layers;
#            l alone sets both)
#   d1, d2 ...  level sampling: P(level s) ~ 2^(-N s) (--level-decay N) instead of uniform
#   b8192 ... queries per step (--batch; default 16384)
#   df60 ... the learning rate decays over the last 0.60 of the run (--decay-fraction; default 0.3)
#   nooff    no neural offset module (--no-offset: the twin's model)
#   bake     the pyramid's last curriculum blur baked into the levels where it ends (--bake-pyramid-blur)
#   peak6 ... the held learning rate 6e-3 (N e-3; --lr; default 3e-3), decaying to the same 3e-4
#   mc20 ... min_cos of the offset's H 0.20 (--min-cos 0.N; default 0.6)
#   be10 ... the curriculum's blur ends at σ 0.10 texel (--blur-end 0.N; default 1)
#   cf20 ... the curriculum ends a fraction 0.20 into the run (--curriculum-fraction 0.N; default 1/3)
#   ds4 ...  the decoder's direction inputs scaled by N while training (--direction-scale N)
#   knee4 ... the log loss's knee K = N: MSE of K log1p(y / K) (--log-knee N; default 1, the authors')
#   ema999 ... export the moving average of the parameters, decay 0.999 per step (--average-decay 0.N)
#   os2 ...  N fixed-point steps of the neural offset (--offset-steps N; 1: the paper's)
#   k256 ...  the query dataset with K buffers per level instead of 128 (datasets/NAME_q_k256 etc.,
#            made by scripts/make-datasets.sh)
# Results: out/ab/MATERIAL_ARM.neumip (material, training log .csv beside it).
# Environment: BUILD (default build-train); PARALLEL=1 trains every material's arms at once.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build-train}
TRAIN="$BUILD/train/neumip-train"
minutes=$1; shift
arms=(); materials=()
while [ $# -gt 0 ] && [ "$1" != -- ]; do arms+=("$1"); shift; done
[ "${1:-}" != -- ] || { shift; materials=("$@"); }
[ ${#materials[@]} -gt 0 ] || materials=(specular wool_twisted)
[ ${#arms[@]} -ge 2 ] || { echo "usage: $0 MINUTES ARM ARM [ARM ...] [-- MATERIAL ...]" >&2; exit 2; }
mkdir -p out/ab

features_of() {  # MATERIAL: datasets/features/MATERIAL.exr, made from the dataset's source when missing
    local file="datasets/features/$1.exr"
    if [ ! -f "$file" ]; then
        local source
        source=$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["source"])' "datasets/$1_q/dataset.json")
        mkdir -p datasets/features
        "$BUILD/reference/neumip-reference" features "$source" --out "$file" --threads 2 >&2
    fi
    echo "$file"
}

run_arm() {  # MATERIAL ARM
    local material=$1 arm=$2 dataset="datasets/$1" loss=l1 extra=() buffers="" batch=16384 lr=3e-3
    [ "$material" != specular ] || loss=mse+l1
    for option in ${arm//+/ }; do
        case $option in
            base) ;;
            queries) dataset="datasets/${material}_q" ;;
            mirror) dataset="datasets/${material}_qm" ;;
            mirror[0-9]*) dataset="datasets/${material}_qm${option#mirror}" ;;
            grazing) dataset="datasets/${material}_qg" ;;
            grazing[0-9]*) dataset="datasets/${material}_qg${option#grazing}" ;;
            log) loss=log ;;
            rel) loss=relmse ;;
            cos) extra+=(--cosine-factored) ;;
            half) extra+=(--decoder-inputs wi wo half) ;;
            pyr) extra+=(--pyramid-curriculum) ;;
            bake) extra+=(--bake-pyramid-blur) ;;
            lr[0-9]*) extra+=(--latent-lr-scale "${option#lr}") ;;
            c[0-9]*) extra+=(--channels "${option#c}") ;;
            h[0-9]*) extra+=(--hidden "${option#h}") ;;
            oc[0-9]*) extra+=(--offset-channels "${option#oc}") ;;
            o[0-9]*) extra+=(--offset-hidden "${option#o}") ;;
            l[0-9]*) extra+=(--layers "${option#l}") ;;
            ol[0-9]*) extra+=(--offset-layers "${option#ol}") ;;
            d[0-9]*) extra+=(--level-decay "${option#d}") ;;
            k[0-9]*) buffers="_$option" ;;
            b[0-9]*) batch=${option#b} ;;
            peak[0-9]*) lr="${option#peak}e-3" ;;
            nooff) extra+=(--no-offset) ;;
            df[0-9]*) extra+=(--decay-fraction "0.${option#df}") ;;
            os[0-9]*) extra+=(--offset-steps "${option#os}") ;;
            mc[0-9]*) extra+=(--min-cos "0.${option#mc}") ;;
            be[0-9]*) extra+=(--blur-end "0.${option#be}") ;;
            cf[0-9]*) extra+=(--curriculum-fraction "0.${option#cf}") ;;
            ds[0-9]*) extra+=(--direction-scale "${option#ds}") ;;
            knee[0-9]*) extra+=(--log-knee "${option#knee}") ;;
            ema[0-9]*) extra+=(--average-decay "0.${option#ema}") ;;
            feat) extra+=(--init-features "$(features_of "$material")") ;;
            *) echo "unknown recipe option $option" >&2; return 2 ;;
        esac
    done
    dataset+=$buffers
    local out="out/ab/${material}_${arm//+/_}.neumip"
    local cmd=("$TRAIN" "$dataset" --out "$out" --name "${material}_${arm//+/_}" --seed 1 --threads 1
               --iterations 1000000 --batch "$batch" --lr "$lr" --final-lr 3e-4 --max-minutes "$minutes" --loss "$loss"
               "${extra[@]}" --log "${out%.neumip}.csv" --checkpoint "out/ab/${material}_${arm//+/_}.ckpt")
    echo "+ ${cmd[*]}"
    "${cmd[@]}" > "${out%.neumip}.log" 2>&1
}

# PARALLEL=1: every material's arms at once (all runs share the machine equally); otherwise one
# material after another, its arms side by side.
status=0
pids=()
for material in "${materials[@]}"; do
    for arm in "${arms[@]}"; do run_arm "$material" "$arm" & pids+=($!); done
    if [ -z "${PARALLEL:-}" ]; then
        for pid in "${pids[@]}"; do wait "$pid" || status=1; done
        pids=()
    fi
done
for pid in "${pids[@]}"; do wait "$pid" || status=1; done
folders=()
for material in "${materials[@]}"; do
    for arm in "${arms[@]}"; do folders+=("out/ab/${material}_${arm//+/_}.neumip"); done
done
/usr/bin/python3 scripts/plot_training.py --table "${folders[@]}"
exit $status
