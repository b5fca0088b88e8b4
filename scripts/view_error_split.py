#!/usr/bin/env python3
"""Splits one report view's error into bias and the rest (docs/training.md, "A GGX lobe").

    scripts/view_error_split.py MATERIAL.neumip VIEW [--threshold 4]     (BUILD: default build)

Renders VIEW of scenes/evaluation/plane_views.json with MATERIAL through neumip-capture (OSMesa,
linear EXR) and compares it with each cached reference render of that view and the material's
source in report/cache/ (filled by scripts/make-report.sh: the report's seed and its second
seed): linear PSNR at peak 1, the per-channel means, the share of the squared error that is the
mean difference (bias), the mean relative error on pixels whose reference exceeds THRESHOLD in
some channel, and the fraction of reference values above 1 (how HDR the view is).
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

from make_card import capture_binary, psnr, read_exr

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("material")
    parser.add_argument("view")
    parser.add_argument("--threshold", type=float, default=4.0)
    args = parser.parse_args()
    capture = capture_binary("build")

    views = json.load(open(os.path.join(ROOT, "scenes/evaluation/plane_views.json")))
    shots = [s for s in views["shots"] if s["name"] == args.view]
    if not shots:
        sys.exit(f"view_error_split: no view {args.view} in scenes/evaluation/plane_views.json")
    material = json.load(open(os.path.join(args.material, "material.json")))
    source = os.path.basename(material.get("training", {}).get("source", "")) or material["name"] + ".json"
    references = []
    for f in sorted(glob.glob(os.path.join(ROOT, "report/cache/*.json"))):
        j = json.load(open(f))
        if j.get("name") == args.view and os.path.basename(j.get("material", "")) == source:
            references.append(f[:-5] + ".exr")
    if not references:
        sys.exit(f"view_error_split: no cached reference of {args.view} for {source} in report/cache "
                 "(run scripts/make-report.sh first)")

    with tempfile.TemporaryDirectory() as tmp:
        shot = dict(shots[0], output="view.exr")
        scene = {"defaults": dict(views["defaults"], material=os.path.abspath(args.material)), "shots": [shot]}
        with open(os.path.join(tmp, "scene.json"), "w") as f:
            json.dump(scene, f)
        subprocess.run([os.path.abspath(capture), "--backend", "osmesa", "scene.json"], cwd=tmp, check=True,
                       stdout=subprocess.DEVNULL)
        render = read_exr(os.path.join(tmp, "view.exr"))

    images = [read_exr(path) for path in references]
    for path, ref in zip(references, images):
        d = render - ref
        mse = float((d ** 2).mean())
        bright = ref.max(axis=-1) > args.threshold
        print(f"{args.view} against {os.path.relpath(path, ROOT)}:")
        print(f"  PSNR {psnr(render, ref):.2f} dB linear; reference mean {ref.mean(axis=(0, 1)).round(4)}, "
              f"render mean {render.mean(axis=(0, 1)).round(4)}")
        print(f"  bias share of the squared error {d.mean() ** 2 / mse:.4f}; reference values above 1: "
              f"{(ref > 1).mean():.3f} (mean {ref.mean():.3f}, peak {ref.max():.2f})")
        if bright.any():
            print(f"  pixels above {args.threshold}: {bright.mean():.3f}, mean relative error "
                  f"{np.abs(d)[bright].mean() / ref[bright].mean():.4f}")
    if len(images) == 2:
        print(f"  the two references against each other: {psnr(*images):.2f} dB")


if __name__ == "__main__":
    main()
