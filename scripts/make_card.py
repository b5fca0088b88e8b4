#!/usr/bin/python3
"""Material card: reference against NeuMIP on one held-out direction pair at levels 0, 2, 4.

    /usr/bin/python3 scripts/make_card.py MATERIAL.neumip DATASET [--levels 0 2 4] [--pair INDEX]

Writes MATERIAL/card.png and MATERIAL/card.md.

- The pair: a `"split": "validation"` pair of DATASET/dataset.json (never trained on); by default
  the first whose light is 25°-60° from the normal, so that relief casts visible shadows.
- Reference at level s: the pair's σ0 image (float EXR, top row first) blurred periodically by
  sqrt(σ_s² − σ0²) level-0 texels, σ_s = σ0·2^s (docs/conventions.md, "Dataset levels"): the
  same wrapped kernel as imaging/periodic_blur.cpp (truncated at 4σ, normalised), applied by FFT.
- NeuMIP at level s: `neumip-capture` on a flat-mode scene (docs/scene-format.md), one pixel per
  level-0 texel, wi/wo = the pair's x, y, written to a temporary folder as EXR.
- One exposure for every panel, from the reference: the 99th percentile of the largest channel of
  the three reference images maps to 1, so the brightest 1 % alone may clip. Linear → sRGB.
- PSNR per panel: linear RGB, peak 1, all pixels of that level (the measure of
  `training.validation.psnr_db`).

Environment: BUILD (default build-gl) holds app/neumip-capture; CAPTURE_BACKEND (default auto).
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np


def die(msg):
    sys.exit(f"make_card: {msg}")


def read_exr(path):
    import OpenImageIO as oiio
    buf = oiio.ImageBuf(path)
    if buf.has_error:
        die(f"{path}: {buf.geterror()}")
    px = buf.get_pixels(oiio.FLOAT)
    if px is None:
        die(f"{path}: cannot read pixels")
    if px.ndim == 2:
        px = px[:, :, None]
    if px.shape[2] == 1:
        px = np.repeat(px, 3, axis=2)
    return px[:, :, :3].astype(np.float64)


def wrapped_kernel(sigma, n):
    """imaging/periodic_blur.cpp's kernel: Gaussian taps |d| <= ceil(4σ), folded onto n positions."""
    w = np.zeros(n)
    radius = int(math.ceil(4.0 * sigma))
    d = np.arange(-radius, radius + 1)
    g = np.exp(-0.5 * d * d / (sigma * sigma))
    np.add.at(w, d % n, g)
    return w / g.sum()


def periodic_blur(image, sigma):
    if sigma <= 0:
        return image.copy()
    h, w = image.shape[:2]
    kx = np.fft.fft(wrapped_kernel(sigma, w))
    ky = np.fft.fft(wrapped_kernel(sigma, h))
    f = np.fft.fft2(image, axes=(0, 1)) * (ky[:, None] * kx[None, :])[:, :, None]
    return np.real(np.fft.ifft2(f, axes=(0, 1)))


def psnr(a, b):
    mse = float(np.mean((a - b) ** 2))
    return float("inf") if mse == 0 else -10.0 * math.log10(mse)


def to_srgb(linear, scale):
    x = np.clip(linear * scale, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def pick_pair(pairs, index):
    held_out = [p for p in pairs if p.get("split") == "validation"]
    if not held_out:
        die("the dataset has no validation pairs")
    if index is not None:
        if not 0 <= index < len(held_out):
            die(f"--pair {index}: the dataset has {len(held_out)} validation pairs")
        return index, held_out[index]
    for i, p in enumerate(held_out):
        theta_i = math.degrees(math.acos(max(-1.0, min(1.0, p["wi"][2]))))
        if 25.0 <= theta_i <= 60.0:
            return i, p
    return 0, held_out[0]


def capture_binary(default_build):
    """neumip-capture of the build folder $BUILD (default `default_build`), which must be built."""
    build = os.environ.get("BUILD", default_build)
    capture = os.path.join(build, "app", "neumip-capture")
    if not os.access(capture, os.X_OK):
        die(f"{capture} not built (cmake -S . -B {build} -DCMAKE_BUILD_TYPE=Release && "
            f"cmake --build {build} --target neumip-capture)")
    return capture


def capture_flat_shots(capture, material, defaults, shots, folder):
    """Renders flat-mode `shots` (each with its "output") of `material` with `capture`, the scene
    written into `folder`; the backend is $CAPTURE_BACKEND (default auto)."""
    scene = {"defaults": {"material": os.path.abspath(material), "mode": "flat", "frames": 1, **defaults},
             "shots": shots}
    scene_path = os.path.join(folder, "flat_scene.json")
    with open(scene_path, "w") as f:
        json.dump(scene, f, indent=1)
    cmd = [capture, "--backend", os.environ.get("CAPTURE_BACKEND", "auto"), scene_path]
    print("+ " + " ".join(cmd), flush=True)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stdout)
        die(f"neumip-capture failed (status {r.returncode}) on {scene_path}")


def fmt(x, digits=2):
    return "–" if x is None else f"{x:.{digits}f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("material", help="trained material folder NAME.neumip")
    ap.add_argument("dataset", help="the dataset it was trained on (dataset.json + images/)")
    ap.add_argument("--levels", type=int, nargs="+", default=[0, 2, 4])
    ap.add_argument("--pair", type=int, help="index among the validation pairs (default: see above)")
    args = ap.parse_args()

    material_json = os.path.join(args.material, "material.json")
    dataset_json = os.path.join(args.dataset, "dataset.json")
    for f in (material_json, dataset_json):
        if not os.path.isfile(f):
            die(f"{f}: missing")
    with open(material_json) as f:
        material = json.load(f)
    with open(dataset_json) as f:
        dataset = json.load(f)

    sigma0 = float(dataset["base_radius"])
    levels_in_material = int(material["pyramid"]["levels"])
    for s in args.levels:
        if not 0 <= s < levels_in_material:
            die(f"level {s}: the material has levels 0..{levels_in_material - 1}")
    index, pair = pick_pair(dataset["pairs"], args.pair)
    image_path = os.path.join(args.dataset, pair["image"])
    sigma_image = read_exr(image_path)
    res = int(dataset["resolution"])
    if sigma_image.shape[:2] != (res, res):
        die(f"{image_path}: {sigma_image.shape[1]}x{sigma_image.shape[0]}, dataset.json says {res}")
    if int(material["pyramid"]["resolution"]) != res:
        die(f"{material_json}: pyramid resolution {material['pyramid']['resolution']}, dataset {res}")

    capture = capture_binary("build-gl")
    references, renders = [], []
    with tempfile.TemporaryDirectory(prefix="neumip-card-") as tmp:
        shots = []
        for s in args.levels:
            shots.append({"name": f"level{s}", "level": s, "output": os.path.join(tmp, f"level{s}.exr")})
        capture_flat_shots(capture, args.material, {"wi": [pair["wi"][0], pair["wi"][1]],
                                                     "wo": [pair["wo"][0], pair["wo"][1]]}, shots, tmp)
        for s, shot in zip(args.levels, shots):
            sigma_s = sigma0 * 2.0 ** s
            references.append(periodic_blur(sigma_image, math.sqrt(max(sigma_s ** 2 - sigma0 ** 2, 0.0))))
            render = read_exr(shot["output"])
            if render.shape != references[-1].shape:
                die(f"neumip-capture wrote {render.shape[1]}x{render.shape[0]} for level {s}, expected {res}x{res}")
            renders.append(render)

    scores = [psnr(n, ref) for n, ref in zip(renders, references)]
    peak = float(np.percentile(np.concatenate([ref.max(axis=2).ravel() for ref in references]), 99.0))
    scale = 1.0 / peak if peak > 0 else 1.0
    exposure_stops = math.log2(scale)

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    name = material.get("name", os.path.basename(os.path.normpath(args.material)))
    panel_in = res / 100.0 if res >= 128 else 1.6
    rows = len(args.levels)
    fig, axes = plt.subplots(rows, 2, figsize=(2 * panel_in + 0.3, rows * (panel_in + 0.35) + 0.6), dpi=100,
                             squeeze=False)
    for row, (s, ref, neu, score) in enumerate(zip(args.levels, references, renders, scores)):
        for col, (img, label) in enumerate(((ref, "reference"), (neu, "NeuMIP"))):
            ax = axes[row][col]
            ax.imshow(to_srgb(img, scale), interpolation="nearest")
            ax.set_xticks([])
            ax.set_yticks([])
            sigma_s = sigma0 * 2 ** s
            text = f"L{s} (σ {sigma_s:g} texels) {label}"
            if col == 1:
                text += f"\nPSNR {score:.2f} dB"
            ax.set_title(text, fontsize=8)
    wi, wo = pair["wi"], pair["wo"]
    fig.suptitle(f"{name}: held-out pair {index}\nωi ({wi[0]:.2f}, {wi[1]:.2f}), ωo ({wo[0]:.2f}, {wo[1]:.2f}), "
                 f"exposure {exposure_stops:+.2f} stops", fontsize=8)
    fig.tight_layout()
    card_png = os.path.join(args.material, "card.png")
    fig.savefig(card_png)
    plt.close(fig)

    training = material.get("training", {})
    validation = training.get("validation", {})
    per_level = validation.get("psnr_db", [])
    log_rmse = validation.get("log_rmse")
    train_psnr = validation.get("train_psnr_db")
    minutes = training.get("training_seconds")
    lines = [f"# {name}", ""]
    if material.get("description"):
        lines += [material["description"], ""]
    lines += [
        "| | |", "|---|---|",
        f"| source | `{training.get('source', dataset.get('source', '?'))}` |",
        f"| dataset | `{args.dataset}` ({dataset.get('kind', 'images')}, {res}², σ0 {sigma0:g} texels, "
        f"{dataset.get('spp', '?')} spp) |",
        f"| training | {fmt(minutes / 60.0 if minutes is not None else None, 1)} min, "
        f"{training.get('iterations', '?')} steps, batch {training.get('batch', '?')}, "
        f"loss `{training.get('loss', '?')}`, stopped: {training.get('stopped', '?')} |",
        f"| model | {material['pyramid']['levels']} levels, {material['pyramid']['channels']} channels, "
        f"offset {'on' if material.get('offset') else 'off'} |",
        "",
    ]
    if training.get("command"):
        lines += ["Command:", "", "```", training["command"], "```", ""]
    if per_level:
        header = "| | " + " | ".join(f"L{s}" for s in range(len(per_level))) + " | mean |"
        lines += ["Held-out PSNR per level (dB, linear RGB, peak 1, every pixel of the "
                  f"{validation.get('pairs', '?')} held-out pairs; `training.validation`):", "",
                  header, "|---|" + "---|" * (len(per_level) + 1)]
        lines.append("| held-out PSNR | " + " | ".join(fmt(x) for x in per_level) +
                     f" | {fmt(float(np.mean(per_level)))} |")
        if train_psnr:
            lines.append("| training PSNR | " + " | ".join(fmt(x) for x in train_psnr) +
                         f" | {fmt(float(np.mean(train_psnr)))} |")
        held_out_queries = validation.get("held_out_queries", {}).get("psnr_db")
        if held_out_queries:
            lines.append("| held-out queries | " + " | ".join(fmt(x) for x in held_out_queries) +
                         f" | {fmt(float(np.mean(held_out_queries)))} |")
            if train_psnr:
                gap = [t - q for t, q in zip(train_psnr, held_out_queries)]
                lines.append("| train − held-out queries | " + " | ".join(fmt(x) for x in gap) +
                             f" | {fmt(float(np.mean(gap)))} |")
        if log_rmse:
            lines.append("| log RMSE | " + " | ".join(fmt(x, 4) for x in log_rmse) +
                         f" | {fmt(float(np.mean(log_rmse)), 4)} |")
        lines.append("")
    lines += [
        f"Card: held-out pair {index} (`{pair['image']}`), ωi = ({wi[0]:.3f}, {wi[1]:.3f}, {wi[2]:.3f}), "
        f"ωo = ({wo[0]:.3f}, {wo[1]:.3f}, {wo[2]:.3f}); reference = that σ0 image blurred periodically to "
        f"σ0·2^s, NeuMIP = `neumip-capture` flat mode; one exposure ({exposure_stops:+.2f} stops, the "
        "reference's 99th percentile to 1), sRGB. PSNR of each panel: "
        + ", ".join(f"L{s} {sc:.2f} dB" for s, sc in zip(args.levels, scores)) + ".",
        "",
        "![card](card.png)",
        "",
    ]
    if os.path.isfile(os.path.join(args.material, "training.png")):
        lines += ["Loss and held-out PSNR over training time (`training.csv`):", "", "![training](training.png)", ""]
    card_md = os.path.join(args.material, "card.md")
    with open(card_md, "w") as f:
        f.write("\n".join(lines))
    print(f"wrote {card_png} and {card_md}")
    for s, sc in zip(args.levels, scores):
        print(f"  level {s}: PSNR {sc:.2f} dB")


if __name__ == "__main__":
    main()
