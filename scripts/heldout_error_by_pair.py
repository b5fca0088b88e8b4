#!/usr/bin/env python3
"""Where a material's level-0 held-out error is: per held-out direction pair of its dataset.

Renders every held-out pair of DATASET flat at level 0 with neumip-capture (the GL renderer,
one pixel per texel, exactly what the trainer validates), compares it with the pair's image and
prints the pairs that hold the most squared error, with their light and view elevations and the
least-squares scale from render to truth (above 1: too dim), and the share of the error held by
the pairs with a direction below --low degrees.

    scripts/heldout_error_by_pair.py materials/wool.neumip datasets/wool_qg
Environment: BUILD (default build) holds app/neumip-capture; CAPTURE_BACKEND (default auto).
"""
import argparse
import json
import math
import os
import tempfile

import numpy as np

from make_card import capture_binary, capture_flat_shots, read_exr


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("material")
    parser.add_argument("dataset")
    parser.add_argument("--top", type=int, default=8, help="pairs listed")
    parser.add_argument("--low", type=float, default=20.0, help="elevation (degrees) counted as low")
    a = parser.parse_args()
    capture = capture_binary("build")
    index = json.load(open(os.path.join(a.dataset, "dataset.json")))
    pairs = [p for p in index["pairs"] if p["split"] == "validation"]
    with tempfile.TemporaryDirectory(prefix="neumip-pairs-") as tmp:
        shots = [{"name": f"pair{k:03d}", "wi": p["wi"][:2], "wo": p["wo"][:2], "level": 0,
                  "output": os.path.join(tmp, f"pair{k:03d}.exr")} for k, p in enumerate(pairs)]
        capture_flat_shots(capture, a.material, {}, shots, tmp)
        images = [(read_exr(s["output"]), read_exr(os.path.join(a.dataset, p["image"]))) for s, p in zip(shots, pairs)]
    mse = np.array([np.mean((rendered - truth) ** 2) for rendered, truth in images])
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
    for k in np.argsort(-mse)[: a.top]:
        print(f"{k:4d} {100 * mse[k] / total:5.1f} % {elevation(pairs[k]['wi']):9.1f}° {elevation(pairs[k]['wo']):9.1f}° {scale[k]:6.3f}")
    low = [min(elevation(p["wi"]), elevation(p["wo"])) < a.low for p in pairs]
    print(f"pairs with a direction below {a.low:g}°: {sum(low)}, holding {100 * mse[low].sum() / total:.1f} % of the error")


if __name__ == "__main__":
    main()
