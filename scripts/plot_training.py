#!/usr/bin/python3
"""Plots neumip-train CSV logs: loss and held-out validation PSNR over training time.

  plot_training.py LOG.csv OUT.png [--title TITLE]       one run: loss + PSNR per level
  plot_training.py --combined OUT.png A.csv B.csv ...    several runs: mean PSNR over time
  plot_training.py --table M.neumip ...                   Markdown table of the materials'
                                                          validation PSNR per level and time
  plot_training.py --time-to-quality A.csv ...            minutes to reach within 0.5 / 1 dB
                                                          of the final watched PSNR

Uses Debian's python3-matplotlib (run it with /usr/bin/python3).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_log(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        raise SystemExit(f"{path}: no rows")
    levels = sorted((k for k in rows[0] if k.startswith("val_psnr_l")), key=lambda k: int(k[len("val_psnr_l"):]))
    return rows, levels


def minutes(rows):
    return [float(r["seconds"]) / 60 for r in rows]


def plot_one(log, out, title):
    rows, levels = read_log(log)
    t = minutes(rows)
    fig, (ax_loss, ax_psnr) = plt.subplots(1, 2, figsize=(11, 4))
    loss = [(x, float(r["loss"])) for x, r in zip(t, rows) if r["loss"] not in ("", "nan")]
    ax_loss.semilogy([x for x, _ in loss], [y for _, y in loss])
    ax_loss.set_xlabel("training time (min)")
    ax_loss.set_ylabel("training loss (mean since previous row)")
    ax_loss.grid(True, which="both", alpha=0.3)
    for key in levels:
        ax_psnr.plot(t, [float(r[key]) for r in rows], label="level " + key[len("val_psnr_l"):], linewidth=1)
    ax_psnr.plot(t, [float(r["val_psnr_mean"]) for r in rows], "k", label="mean", linewidth=2)
    ax_psnr.set_xlabel("training time (min)")
    ax_psnr.set_ylabel("held-out PSNR (dB, watched subset)")
    ax_psnr.grid(True, alpha=0.3)
    ax_psnr.legend(fontsize=7, ncol=2)
    fig.suptitle(title or os.path.basename(log))
    fig.tight_layout()
    fig.savefig(out, dpi=90)


def plot_combined(out, logs):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for log in logs:
        rows, _ = read_log(log)
        ax.plot(minutes(rows), [float(r["val_psnr_mean"]) for r in rows],
                label=os.path.splitext(os.path.basename(log))[0])
    ax.set_xlabel("training time (min)")
    ax.set_ylabel("held-out PSNR, mean over levels (dB)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=90)


def table(materials):
    import json
    rows = []
    levels = 0
    for folder in materials:
        with open(os.path.join(folder, "material.json")) as f:
            m = json.load(f)
        t = m.get("training") or {}
        psnr = t.get("validation", {}).get("psnr_db", [])
        levels = max(levels, len(psnr))
        v = t.get("validation", {})
        log_rmse = v.get("log_rmse", [])
        train = v.get("train_psnr_db", [])
        gap = f"{train[0] - psnr[0]:.2f}" if train and psnr else "–"
        dec = m.get("decoder", {})
        recipe = t.get("dataset_kind", "images") + (" cos" if dec.get("cosine_factored") else "") + \
            (" half" if "half" in dec.get("inputs", []) else "")
        rows.append((m["name"], "yes" if m.get("offset") else "no", t.get("loss", "?"), recipe, psnr,
                     f"{log_rmse[0]:.4f}" if log_rmse else "–", gap,
                     t.get("training_seconds", 0) / 60, t.get("iterations", 0), t.get("samples", 0)))
    head = "| material | offset | loss | data, decoder | " + " | ".join(f"L{s}" for s in range(levels)) + \
           " | mean | L0 log RMSE | L0 train − held-out | minutes | steps | samples |"
    print(head)
    print("|" + "---|" * (head.count("|") - 1))
    for name, off, loss, recipe, psnr, log_rmse, gap, minutes_, steps, samples in rows:
        cells = " | ".join(f"{p:.2f}" for p in psnr)
        mean = sum(psnr) / len(psnr) if psnr else 0
        print(f"| {name} | {off} | {loss} | {recipe} | {cells} | {mean:.2f} | {log_rmse} | {gap} | {minutes_:.1f} | "
              f"{steps} | {samples / 1e6:.0f} M |")


def time_to_quality(logs):
    print("| run | final watched PSNR (dB) | min until within 1 dB for good | within 0.5 dB for good |")
    print("|---|---|---|---|")
    for log in logs:
        rows, _ = read_log(log)
        t = minutes(rows)
        p = [float(r["val_psnr_mean"]) for r in rows]
        final = p[-1]

        def reach(margin):
            # From when on the curve stays within the margin (a noisy curve may touch it earlier).
            below = [i for i, v in enumerate(p) if v < final - margin]
            return t[below[-1] + 1] if below else t[0]
        print(f"| {os.path.splitext(os.path.basename(log))[0]} | {final:.2f} | {reach(1.0):.1f} | {reach(0.5):.1f} |")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--combined", metavar="OUT.png")
    p.add_argument("--table", action="store_true")
    p.add_argument("--time-to-quality", action="store_true")
    p.add_argument("--title")
    p.add_argument("files", nargs="+")
    a = p.parse_args()
    if a.table:
        table(a.files)
    elif a.time_to_quality:
        time_to_quality(a.files)
    elif a.combined:
        plot_combined(a.combined, a.files)
    else:
        if len(a.files) != 2:
            p.error("expected LOG.csv OUT.png")
        plot_one(a.files[0], a.files[1], a.title)


if __name__ == "__main__":
    main()
