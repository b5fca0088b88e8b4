#!/usr/bin/python3
"""Makes a tileable heightfield material source from scratch: rounded cobblestones in mortar.

    /usr/bin/python3 scripts/make_heightfield_source.py OUT_DIR [--size 256] [--seed 3]
                     [--stones 5] [--json SOURCE.json]

Writes OUT_DIR/height.png (16-bit, one channel), OUT_DIR/albedo.png (8-bit RGB) and
OUT_DIR/specular.png (8-bit, one channel, the GGX lobe weight ks), all SIZE x SIZE, one period,
top row first with v up (docs/material-sources.md). With --json it also writes a `heightfield`
source file that names them (paths relative to the source file).

Everything is exactly periodic with period 1: the stones are the Voronoi cells of a jittered
STONES x STONES grid of sites on the torus (distances wrap around), and every noise is a sum of
Fourier modes with integer frequencies, so column 0 continues column SIZE-1 and row 0 continues
row SIZE-1 (the script checks the seams before writing).

Albedo: the reference renderer reads image values as they are (docs/material-sources.md: linear
values), so albedo.png holds linear reflectance in its 8-bit code values. The stone colours are
chosen as sRGB colours and converted to linear before writing.
"""
import argparse
import json
import os
import sys

import numpy as np


def periodic_noise(n, rng, max_freq, slope=1.0):
    """Zero-mean periodic noise of unit standard deviation on an n x n grid of texel centres:
    random Fourier modes with integer frequencies |k| <= max_freq, amplitude |k|^-slope."""
    x = (np.arange(n) + 0.5) / n
    u, v = np.meshgrid(x, x[::-1])  # row 0 is the top (v near 1)
    out = np.zeros((n, n))
    for kx in range(-max_freq, max_freq + 1):
        for ky in range(0, max_freq + 1):
            if ky == 0 and kx <= 0:
                continue
            k = np.hypot(kx, ky)
            if k > max_freq:
                continue
            phase = rng.uniform(0, 2 * np.pi)
            out += k ** -slope * rng.normal() * np.cos(2 * np.pi * (kx * u + ky * v) + phase)
    out -= out.mean()
    return out / (out.std() + 1e-12)


def periodic_blur(a, sigma):
    """Gaussian blur of standard deviation sigma texels, wrapping around (FFT)."""
    n = a.shape[0]
    k = np.fft.fftfreq(n)
    g = np.exp(-2 * (np.pi * sigma) ** 2 * (k[:, None] ** 2 + k[None, :] ** 2))
    return np.real(np.fft.ifft2(np.fft.fft2(a) * g))


def voronoi(n, sites):
    """Per texel: index of the nearest site (on the torus), distance to it, distance to the
    nearest Voronoi edge (the bisector with the closest other site), all in periods."""
    x = (np.arange(n) + 0.5) / n
    u, v = np.meshgrid(x, x[::-1])
    p = np.stack([u, v], axis=-1)                      # n x n x 2
    copies, owner = [], []
    for dx in (-1, 0, 1):
        for dy in (-1, 0, 1):
            copies.append(sites + np.array([dx, dy]))
            owner.append(np.arange(len(sites)))
    copies = np.concatenate(copies)                      # 9S x 2
    owner = np.concatenate(owner)
    d2 = ((p[:, :, None, :] - copies[None, None, :, :]) ** 2).sum(-1)  # n x n x 9S
    nearest = d2.argmin(-1)
    a = copies[nearest]                                  # n x n x 2
    # Distance from p to the bisector of a and each other copy b: ((b-a)·(p-(a+b)/2))/|b-a|,
    # negated so that it is positive on a's side.
    b = copies[None, None, :, :]
    ab = b - a[:, :, None, :]
    length = np.linalg.norm(ab, axis=-1)
    length = np.where(length < 1e-9, np.inf, length)
    mid = (a[:, :, None, :] + b) / 2
    edge = -((p[:, :, None, :] - mid) * ab).sum(-1) / length
    edge = np.where(np.isinf(length), np.inf, edge)
    return owner[nearest], np.sqrt(d2.min(-1)), edge.min(-1)


def srgb_to_linear(c):
    c = np.asarray(c, dtype=float)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def make(size, stones, seed):
    rng = np.random.default_rng(seed)
    # Jittered grid of sites, alternate rows shifted by half a stone (a laid-cobble look).
    sites = []
    for j in range(stones):
        for i in range(stones):
            shift = 0.5 * (j % 2)
            sites.append([(i + shift + 0.5 + rng.uniform(-0.28, 0.28)) / stones,
                          (j + 0.5 + rng.uniform(-0.22, 0.22)) / stones])
    sites = np.array(sites) % 1.0
    count = len(sites)
    cell, centre, edge = voronoi(size, sites)

    stone = 1.0 / stones
    mortar_half = 0.11 * stone          # half width of the mortar joint
    rounding = 0.24 * stone             # distance over which a stone rounds down to the joint
    mortar_level = 0.12

    fine = periodic_noise(size, rng, 24, slope=0.6)       # grain of the stone surface
    coarse = periodic_noise(size, rng, 6, slope=1.0)      # gentle undulation
    grit = periodic_noise(size, rng, 40, slope=0.2)       # mortar grit

    top = rng.uniform(0.78, 1.0, count)[cell]             # each stone its own height
    t = np.clip((edge - mortar_half) / rounding, 0.0, 1.0)
    profile = np.sin(0.5 * np.pi * t) ** 0.8              # rounded shoulder, flat-ish top
    dome = 1.0 - 0.35 * (centre / (0.75 * stone)) ** 2    # crown towards the centre
    stone_h = mortar_level + (top * np.clip(dome, 0.6, 1.0) - mortar_level) * profile
    stone_h += 0.025 * fine * profile + 0.02 * coarse * profile
    # Mortar: a shallow concave joint with grit; the stone edge rises out of it.
    joint = np.clip(edge / mortar_half, 0.0, 1.0)
    mortar_h = mortar_level * (0.55 + 0.45 * joint ** 2) + 0.012 * grit
    in_mortar = edge < mortar_half
    height = np.where(in_mortar, mortar_h, np.maximum(stone_h, mortar_h))
    height = periodic_blur(height, 1.5)  # rounds off the creases of the cell-edge distance
    height = (height - height.min()) / (height.max() - height.min())

    # Albedo: a few stone colours (sRGB), each stone its own, tinted by noise; mortar sandy grey,
    # darker deep in the joint (dirt).
    palette = np.array([[0.58, 0.56, 0.53],   # grey granite
                        [0.66, 0.53, 0.39],   # sandstone
                        [0.55, 0.36, 0.29],   # red stone
                        [0.33, 0.33, 0.35],   # basalt
                        [0.74, 0.71, 0.64]])  # pale limestone
    choice = rng.integers(0, len(palette), count)
    shade = rng.uniform(0.85, 1.1, count)
    colour = palette[choice][cell] * shade[cell][..., None]
    colour *= (1.0 + 0.10 * fine + 0.06 * coarse)[..., None]
    speckle = periodic_noise(size, rng, 48, slope=0.0)
    colour *= (1.0 - 0.12 * (speckle > 1.6))[..., None]
    mortar_colour = np.array([0.50, 0.47, 0.42]) * (0.7 + 0.3 * joint)[..., None]
    mortar_colour *= (1.0 + 0.08 * grit)[..., None]
    blend = np.clip((edge - mortar_half) / (0.15 * stone), 0.0, 1.0)[..., None]
    albedo_srgb = mortar_colour * (1 - blend) + colour * blend
    albedo = np.clip(srgb_to_linear(np.clip(albedo_srgb, 0, 1)), 0.0, 1.0)

    # Specular weight: stones a little glossy (polished by wear), mortar matte.
    specular = np.clip(0.12 * blend[..., 0] * (1.0 + 0.3 * fine), 0.0, 1.0)
    return height, albedo, specular


def check_periodic(name, a):
    """The seam between the last and the first column/row must look like any other step."""
    a = a.astype(float)
    inner_x = np.abs(np.diff(a, axis=1)).max()
    inner_y = np.abs(np.diff(a, axis=0)).max()
    seam_x = np.abs(a[:, 0] - a[:, -1]).max()
    seam_y = np.abs(a[0] - a[-1]).max()
    if seam_x > inner_x * 1.0001 + 1e-12 or seam_y > inner_y * 1.0001 + 1e-12:
        sys.exit(f"make_heightfield_source: {name} does not tile (seam step {seam_x:.4f}/{seam_y:.4f}, "
                 f"largest inner step {inner_x:.4f}/{inner_y:.4f})")


def write(path, pixels, bits):
    import OpenImageIO as oiio
    pixels = np.ascontiguousarray(pixels)
    channels = 1 if pixels.ndim == 2 else pixels.shape[2]
    kind = oiio.UINT16 if bits == 16 else oiio.UINT8
    scale = 65535.0 if bits == 16 else 255.0
    dtype = np.uint16 if bits == 16 else np.uint8
    codes = np.round(np.clip(pixels, 0, 1) * scale).astype(dtype)
    codes = codes.reshape(pixels.shape[0], pixels.shape[1], channels)
    spec = oiio.ImageSpec(pixels.shape[1], pixels.shape[0], channels, kind)
    spec.attribute("DateTime", "")
    out = oiio.ImageOutput.create(path)
    if out is None or not out.open(path, spec) or not out.write_image(codes) or not out.close():
        sys.exit(f"make_heightfield_source: cannot write {path}: {oiio.geterror()}")
    back = oiio.ImageBuf(path).get_pixels(kind)
    if back is None or back.shape != codes.shape or not np.array_equal(back, codes):
        sys.exit(f"make_heightfield_source: {path} does not read back as written")
    return codes[:, :, 0] if channels == 1 else codes


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out_dir")
    ap.add_argument("--size", type=int, default=256, help="texels per period (default 256)")
    ap.add_argument("--stones", type=int, default=5, help="stones per period along each axis (default 5)")
    ap.add_argument("--seed", type=int, default=3)
    ap.add_argument("--json", help="also write a heightfield source file here")
    ap.add_argument("--height-scale", type=float, default=0.05, help="H of the source file (periods)")
    args = ap.parse_args()

    height, albedo, specular = make(args.size, args.stones, args.seed)
    os.makedirs(args.out_dir, exist_ok=True)
    files = {}
    for name, pixels, bits in (("height", height, 16), ("albedo", albedo, 8), ("specular", specular, 8)):
        path = os.path.join(args.out_dir, name + ".png")
        codes = write(path, pixels, bits)
        check_periodic(name, codes)
        files[name] = path
        print(f"wrote {path} ({args.size}x{args.size}, {bits}-bit)")

    if args.json:
        base = os.path.dirname(os.path.abspath(args.json))
        rel = {k: os.path.relpath(os.path.abspath(v), base) for k, v in files.items()}
        source = {
            "kind": "heightfield",
            "name": os.path.splitext(os.path.basename(args.json))[0],
            "description": f"Rounded cobblestones in sandy mortar joints: {args.stones}x{args.stones} stones "
                           f"per period (periodic Voronoi cells), five stone colours, {args.size}² heightfield, "
                           f"made by scripts/make_heightfield_source.py --seed {args.seed}",
            "height": rel["height"],
            "height_scale": args.height_scale,
            "albedo": rel["albedo"],
            "brdf": {"specular": rel["specular"], "f0": 0.04, "roughness": 0.3},
        }
        with open(args.json, "w") as f:
            json.dump(source, f, indent=2, ensure_ascii=False)
            f.write("\n")
        print(f"wrote {args.json}")


if __name__ == "__main__":
    main()
