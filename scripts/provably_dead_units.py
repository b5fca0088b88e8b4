#!/usr/bin/python3
"""Hidden ReLU units of a material's networks that interval bounds prove dead (pre-activation
<= 0 for every input) or always active (>= 0), per layer (docs/rendering.md, "The frame, lever
by lever"). A dead unit could be left out of the generated shader without changing a bit.

    /usr/bin/python3 scripts/provably_dead_units.py materials/*.neumip

Inputs: each latent channel within its range over every texel of every level (a trilinear lookup
is a convex combination of texels), each direction's xy on the unit disk (its contribution to a
first-layer unit is bounded by the norm of its two weights), then box bounds layer by layer.
Prints (dead, always active, units) per hidden layer.
"""
import json
import sys

import numpy as np
import OpenImageIO as oiio


def channel_ranges(path, levels):
    lo = hi = None
    for s in range(levels):
        image = oiio.ImageInput.open(path)
        image.seek_subimage(0, s)
        texels = image.read_image("float")
        image.close()
        texels = texels.reshape(-1, texels.shape[-1])
        lo = texels.min(0) if lo is None else np.minimum(lo, texels.min(0))
        hi = texels.max(0) if hi is None else np.maximum(hi, texels.max(0))
    return lo, hi


def hidden_layer_counts(layers, lo, hi, disk_pairs):
    counts = []
    for k, layer in enumerate(layers[:-1]):
        w, b = np.array(layer["weight"]), np.array(layer["bias"])
        centre, radius = w @ ((lo + hi) / 2) + b, np.abs(w) @ ((hi - lo) / 2)
        if k == 0:
            for i, j in disk_pairs:  # the unit disk instead of its bounding square
                radius -= np.abs(w[:, i]) * (hi[i] - lo[i]) / 2 + np.abs(w[:, j]) * (hi[j] - lo[j]) / 2
                radius += np.hypot(w[:, i], w[:, j])
        upper, lower = centre + radius, centre - radius
        counts.append((int((upper <= 0).sum()), int((lower >= 0).sum()), len(b)))
        lo, hi = np.maximum(lower, 0), np.maximum(upper, 0)
    return counts


for folder in sys.argv[1:]:
    m = json.load(open(f"{folder}/material.json"))
    p = m["pyramid"]
    lo, hi = channel_ranges(f"{folder}/{p['file']}", p["levels"])
    directions = 2 * len(m["decoder"].get("inputs", ["wi", "wo"]))
    ones = np.ones(directions)
    print(folder, "decoder", hidden_layer_counts(m["decoder"]["network"], np.concatenate([-ones, lo]),
                                                 np.concatenate([ones, hi]), [(2 * i, 2 * i + 1) for i in range(directions // 2)]))
    if m.get("offset"):
        o = m["offset"]
        lo, hi = channel_ranges(f"{folder}/{o['file']}", o["levels"])
        c = len(lo)
        print(folder, "offset", hidden_layer_counts(o["network"], np.concatenate([lo, -np.ones(2)]),
                                                    np.concatenate([hi, np.ones(2)]), [(c, c + 1)]))
