#!/usr/bin/env python3
"""Where a material's level-0 held-out error is: per held-out direction pair of its dataset.

Renders every held-out pair of DATASET flat at level 0 with neumip-capture (the GL renderer,
one pixel per texel, exactly what the trainer validates), compares it with the pair's image and
prints the pairs that hold the most squared error, with their light and view elevations and the
least-squares scale from render to truth (above 1: too dim), and the share of the error held by
the pairs with a direction below --low degrees, and how much of it the worst 0.1 / 1 / 5 % of
the pixels hold. With --pictures FILE.png it also draws the listed pairs, a row each: truth |
render | squared error, at an exposure per row that puts the row's 99th percentile of the truth
at white, so whether the error is a bias, an edge or texel noise is seen at a glance.

    scripts/heldout_error_by_pair.py materials/wool.neumip datasets/wool_qg
    scripts/heldout_error_by_pair.py materials/specular.neumip datasets/specular_qm_k256 --top 3 --pictures out/specular_pairs.png
Environment: BUILD (default build) holds app/neumip-capture; CAPTURE_BACKEND (default auto).
"""
import argparse
import json
import math
import os
import tempfile

import numpy as np

from make_card import capture_binary, capture_flat_shots, read_exr, to_srgb


def draw_pairs(path, rows):
    """rows: (title, rendered, truth, squared error per pixel) per pair; one figure row each."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(len(rows), 3, figsize=(9, 3.1 * len(rows)), squeeze=False)
    for (title, rendered, truth, error), ax in zip(rows, axes):
        scale = 1.0 / max(float(np.percentile(truth, 99)), 1e-6)
        ax[0].imshow(to_srgb(truth, scale), origin="lower")
        ax[1].imshow(to_srgb(rendered, scale), origin="lower")
        im = ax[2].imshow(error, origin="lower", cmap="magma")
        fig.colorbar(im, ax=ax[2], fraction=0.046)
        ax[0].set_title(f"{title}: truth (x{scale:.3g})", fontsize=8)
        ax[1].set_title("render (same exposure)", fontsize=8)
        ax[2].set_title("squared error, mean over RGB", fontsize=8)
        for a in ax:
            a.set_axis_off()
    fig.tight_layout()
    fig.savefig(path, dpi=72)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("material")
    parser.add_argument("dataset")
    parser.add_argument("--top", type=int, default=8, help="pairs listed")
    parser.add_argument("--low", type=float, default=20.0, help="elevation (degrees) counted as low")
    parser.add_argument("--pictures", help="PNG of the listed pairs: truth | render | squared error")
    a = parser.parse_args()
    capture = capture_binary("build")
    index = json.load(open(os.path.join(a.dataset, "dataset.json")))
    pairs = [p for p in index["pairs"] if p["split"] == "validation"]
    with tempfile.TemporaryDirectory(prefix="neumip-pairs-") as tmp:
        shots = [{"name": f"pair{k:03d}", "wi": p["wi"][:2], "wo": p["wo"][:2], "level": 0,
                  "output": os.path.join(tmp, f"pair{k:03d}.exr")} for k, p in enumerate(pairs)]
        capture_flat_shots(capture, a.material, {}, shots, tmp)
        images = [(read_exr(s["output"]), read_exr(os.path.join(a.dataset, p["image"]))) for s, p in zip(shots, pairs)]
    # Squared error per pixel (mean over RGB), per pair.
    error_maps = [np.mean((rendered - truth) ** 2, axis=2) for rendered, truth in images]
    mse = np.array([m.mean() for m in error_maps])
    # Least-squares scale from the rendered image to the truth, sum(r t) / sum(r r): above 1,
    # the material is too dim.
    cross = np.array([np.sum(rendered * truth) for rendered, truth in images])
    power = np.array([np.sum(rendered * rendered) for rendered, _ in images])
    scale = cross / np.maximum(power, 1e-30)
    elevation = lambda v: math.degrees(math.asin(min(1.0, v[2])))
    total = mse.sum()
    print(f"{a.material} on {len(pairs)} held-out pairs of {a.dataset}: level 0 PSNR {10 * math.log10(len(pairs) / total):.2f} dB")
    print(f"least-squares scale of the renders to the truth over all pairs: {cross.sum() / power.sum():.3f}")
    print("pair  share  light elev  view elev  scale")
    top = np.argsort(-mse)[: a.top]
    for k in top:
        print(f"{k:4d} {100 * mse[k] / total:5.1f} % {elevation(pairs[k]['wi']):9.1f}° {elevation(pairs[k]['wo']):9.1f}° {scale[k]:6.3f}")
    low = [min(elevation(p["wi"]), elevation(p["wo"])) < a.low for p in pairs]
    print(f"pairs with a direction below {a.low:g}°: {sum(low)}, holding {100 * mse[low].sum() / total:.1f} % of the error")
    # How concentrated the error is: a few glinting texels (specular) or spread (cliff).
    errors = np.concatenate([m.ravel() for m in error_maps])
    order = np.argsort(-errors)
    share = np.cumsum(errors[order]) / max(errors.sum(), 1e-30)
    print("share of the squared error in the pixels with the most: " +
          ", ".join(f"top {100 * f:g} % {100 * share[max(int(f * len(errors)), 1) - 1]:.1f} %" for f in (0.001, 0.01, 0.05)))
    # Their sign: a render too dim or too bright there, or both ways (misshapen peaks).
    rendered = np.concatenate([r.mean(axis=2).ravel() for r, _ in images])
    truth = np.concatenate([t.mean(axis=2).ravel() for _, t in images])
    worst = order[: max(len(errors) // 100, 1)]
    above = rendered[worst] > truth[worst]
    rank = np.searchsorted(np.sort(truth), truth[worst]) / len(truth)
    print(f"worst 1 % of the pixels: render above the truth in {100 * above.mean():.1f} %, below in "
          f"{100 * (1 - above.mean()):.1f} %; their truth's median percentile {100 * np.median(rank):.1f}")
    if a.pictures:
        rows = [(f"pair {k}, {100 * mse[k] / total:.1f} % of the error", *images[k], error_maps[k]) for k in top]
        draw_pairs(a.pictures, rows)
        print(f"wrote {a.pictures}")


if __name__ == "__main__":
    main()
