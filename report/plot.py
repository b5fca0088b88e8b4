#!/usr/bin/python3
"""Error against run time from results.csv: one panel per material source, one point per variant
(filled: PSNR on linear radiance, hollow: on tone-mapped sRGB), the trivial-shader floor as a
dashed line and the reference's own noise (a second seed) as a dotted line."""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    return float(text) if text else math.nan


def main(results, out):
    rows = list(csv.DictReader(open(results)))
    means = [r for r in rows if r["row"] == "mean"]
    floor = [number(r["ms_per_frame"]) for r in rows if r["row"] == "floor"]
    panels = sorted({r["panel"] for r in means})
    columns = 2
    rows_n = (len(panels) + columns - 1) // columns
    fig, axes = plt.subplots(rows_n, columns, figsize=(8.0 * columns, 4.6 * rows_n), squeeze=False)
    palette = plt.get_cmap("tab20").colors
    markers = {"NeuMIP": "o", "float latents": "s", "general shader": "D", "offset off": "v", "classic POM": "*"}
    for ax in axes.flat[len(panels):]:
        ax.axis("off")
    for ax, panel in zip(axes.flat, panels):
        ys = []
        for k, r in enumerate(r for r in means if r["panel"] == panel and r["material"] != "reference"):
            ms = number(r["ms_per_frame"])
            colour = palette[(2 * k) % 20 + (2 * k) // 20 % 2]
            label = f'{r["material"]}: {r["variant"]}'
            marker = markers.get(r["variant"], "o")
            ax.plot(ms, number(r["psnr_linear_db"]), marker, color=colour, label=label)
            ax.plot(ms, number(r["psnr_srgb_db"]), marker, color=colour, markerfacecolor="none")
            ys += [number(r["psnr_linear_db"]), number(r["psnr_srgb_db"])]
        for r in means:
            if r["panel"] == panel and r["material"] == "reference":
                ax.axhline(number(r["psnr_linear_db"]), color="grey", linestyle=":", linewidth=1,
                           label="reference, 2nd seed (linear)")
                ys.append(number(r["psnr_linear_db"]))
        ys = [y for y in ys if math.isfinite(y)]
        if ys:  # axhline does not widen the axis: keep the noise line in view
            ax.set_ylim(min(ys) - 1.0, max(ys) + 1.0)
        if floor and math.isfinite(floor[0]):
            ax.axvline(floor[0], color="black", linestyle="--", linewidth=1, label="trivial shader")
        ax.set_title(panel)
        ax.set_xlabel("ms/frame (median, 512², llvmpipe)")
        ax.set_ylabel("PSNR dB (filled: linear, hollow: sRGB)")
        ax.set_xlim(left=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), ncol=1, frameon=False)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
