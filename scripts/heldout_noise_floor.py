#!/usr/bin/env python3
"""How much of a dataset's held-out PSNR is its own Monte Carlo noise.

Compares the held-out images of DATASET with renders of the same direction pairs at more spp
(TRUTH, an image dataset made with the same --seed, --validation, --max-disk-radius and
--resolution, e.g. `neumip-reference dataset SOURCE --kind images --pairs 0 --validation 40
--spp 64 ...`), per pyramid level: each level is the periodic Gaussian blur of the sigma0 image
with sqrt(sigma_s^2 - sigma0^2) texels (docs/conventions.md, "Dataset levels"). The printed PSNR
is the ceiling the noise alone puts on a model's held-out PSNR at each level.

    scripts/heldout_noise_floor.py datasets/wool_qg out/noise/wool_v64
"""
import argparse
import json

import numpy as np

# The trainer's blur (imaging/periodic_blur.cpp's kernel) and the EXR reader of the material card.
from make_card import periodic_blur, read_exr


def held_out(folder):
    index = json.load(open(folder + "/dataset.json"))
    return index, [p for p in index["pairs"] if p["split"] == "validation"]


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dataset")
    parser.add_argument("truth")
    parser.add_argument("--levels", type=int, default=8)
    a = parser.parse_args()
    index, pairs = held_out(a.dataset)
    truth_index, truth_pairs = held_out(a.truth)
    if len(pairs) != len(truth_pairs):
        raise SystemExit(f"{a.truth}: {len(truth_pairs)} held-out pairs, {a.dataset} has {len(pairs)}")
    for k, (p, q) in enumerate(zip(pairs, truth_pairs)):
        if not (np.allclose(p["wi"], q["wi"], atol=1e-6) and np.allclose(p["wo"], q["wo"], atol=1e-6)):
            raise SystemExit(f"{a.truth}: held-out pair {k} has other directions than {a.dataset}'s")
    sigma0 = index["base_radius"]
    sse = np.zeros(a.levels)
    for p, q in zip(pairs, truth_pairs):
        x, y = read_exr(a.dataset + "/" + p["image"]), read_exr(a.truth + "/" + q["image"])
        for s in range(a.levels):
            blur = np.sqrt((sigma0 * 2**s) ** 2 - sigma0**2)
            sse[s] += np.mean((periodic_blur(x, blur) - periodic_blur(y, blur)) ** 2)
    mse = sse / len(pairs)
    print(f"{a.dataset} ({index['spp']} spp) against {a.truth} ({truth_index['spp']} spp), {len(pairs)} held-out pairs")
    print("level " + " ".join(f"{'L%d' % s:>7}" for s in range(a.levels)))
    print("PSNR  " + " ".join(f"{10 * np.log10(1 / m):7.2f}" for m in mse))


if __name__ == "__main__":
    main()
