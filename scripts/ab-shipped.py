#!/usr/bin/env python3
"""A/B of one change to the shipped materials' own training commands (docs/training.md).

Each named material's recorded command (its material.json's training.command) runs again with
the change, its outputs under out/ab-shipped/ (NAME_SUFFIX.neumip, .csv, .ckpt, .log), all the
named materials side by side, one process each. Then the held-out PSNR per level of each new
file is printed against the shipped one. The shipped files are not touched.

  scripts/ab-shipped.py SUFFIX --set "--light-read 0.25 0.5 1" [--set ...] NAME [NAME ...]
  scripts/ab-shipped.py SUFFIX --dataset datasets/specular_qm_k1024 specular   # another dataset
  scripts/ab-shipped.py SUFFIX --set "--min-cos 0.3" --dry-run wool cliff   # print the commands
  scripts/ab-shipped.py SUFFIX --compare NAME ...                           # the table only
  scripts/ab-shipped.py SUFFIX --ship NAME ...     # adopt: the new files become materials/NAME.neumip

--set "FLAG VALUE..." replaces that flag's values in the command, or adds the flag where the
command has none; "--set FLAG" with no value adds (or keeps) a plain flag.
"""
import argparse
import json
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = Path("out/ab-shipped")


def is_flag(token):
    return token.startswith("--")


def set_flag(args, flag, values):
    """args with FLAG's values replaced by VALUES (FLAG appended when absent)."""
    if flag in args:
        k = args.index(flag)
        end = k + 1
        while end < len(args) and not is_flag(args[end]):
            end += 1
        return args[:k + 1] + values + args[end:]
    return args + [flag] + values


def command_for(name, suffix, changes, dataset=None):
    material = ROOT / "materials" / f"{name}.neumip"
    recorded = json.loads((material / "material.json").read_text())["training"]["command"]
    args = shlex.split(recorded)
    new = f"{name}_{suffix}"
    for flag, values in [("--out", [str(OUT / f"{new}.neumip")]), ("--name", [new]),
                         ("--log", [str(OUT / f"{new}.csv")]), ("--checkpoint", [str(OUT / f"{new}.ckpt")])]:
        if flag not in args:
            sys.exit(f"ab-shipped: {material}/material.json: training.command has no {flag}")
        args = set_flag(args, flag, values)
    if dataset:
        if len(args) < 2 or is_flag(args[1]):
            sys.exit(f"ab-shipped: {material}/material.json: training.command names no dataset after the trainer")
        args[1] = dataset
    for change in changes:
        words = shlex.split(change)
        if not words or not is_flag(words[0]):
            sys.exit(f"ab-shipped: --set \"{change}\": give a flag, then its values")
        args = set_flag(args, words[0], words[1:])
    return args


def ship(name, suffix):
    """out/ab-shipped/NAME_SUFFIX.neumip -> materials/NAME.neumip, with the name and the recorded
    command's output paths back to the shipped ones; its log -> docs/training/NAME.csv."""
    new = f"{name}_{suffix}"
    source, target = ROOT / OUT / f"{new}.neumip", ROOT / "materials" / f"{name}.neumip"
    shipped = json.loads((target / "material.json").read_text())["training"]["command"]
    material = json.loads((source / "material.json").read_text())
    command = material["training"]["command"]
    recorded, shipped_words = shlex.split(command), shlex.split(shipped)
    for flag in ["--out", "--name", "--log", "--checkpoint"]:
        was = shipped_words[shipped_words.index(flag) + 1]
        now = recorded[recorded.index(flag) + 1]
        # The paths and names have no characters the shell quotes, so the words are the text.
        if f"{flag} {now} " not in command + " ":
            sys.exit(f"ab-shipped: {source}: {flag} {now} not found in training.command")
        command = (command + " ").replace(f"{flag} {now} ", f"{flag} {was} ", 1)[:-1]
    material["name"] = name
    material["training"]["command"] = command
    for texture in ["pyramid.exr", "offset.exr"]:
        if (source / texture).exists():
            shutil.copy(source / texture, target / texture)
    (target / "material.json").write_text(json.dumps(material, indent=1, ensure_ascii=False) + "\n")
    shutil.copy(ROOT / OUT / f"{new}.csv", ROOT / "docs" / "training" / f"{name}.csv")
    print(f"shipped {source} as {target}")


def compare(name, suffix):
    def validation(folder):
        training = json.loads((folder / "material.json").read_text())["training"]
        v = training["validation"]
        queries = v.get("held_out_queries", {}).get("psnr_db")
        gap = f"{v['train_psnr_db'][0] - queries[0]:+.2f}" if queries else "–"
        return v["psnr_db"], training["iterations"], gap
    new, new_steps, new_gap = validation(ROOT / OUT / f"{name}_{suffix}.neumip")
    old, old_steps, old_gap = validation(ROOT / "materials" / f"{name}.neumip")
    per_level = " ".join(f"{a - b:+.2f}" for a, b in zip(new, old))
    print(f"| {name} | {suffix} | {new[0]:.2f} / {old[0]:.2f} | {sum(new) / len(new):.2f} / {sum(old) / len(old):.2f} "
          f"| {new_steps} / {old_steps} | {per_level} | {new_gap} / {old_gap} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("suffix", help="names the new files: NAME_SUFFIX")
    parser.add_argument("names", nargs="+", help="shipped materials (materials/NAME.neumip)")
    parser.add_argument("--set", action="append", default=[], metavar='"FLAG VALUE..."', help="the change")
    parser.add_argument("--dataset", help="train on this dataset instead of the recorded one")
    parser.add_argument("--dry-run", action="store_true", help="print the commands, run nothing")
    parser.add_argument("--compare", action="store_true", help="print the table of finished runs only")
    parser.add_argument("--ship", action="store_true", help="make the finished runs' files the shipped ones")
    a = parser.parse_args()
    if a.ship:
        for name in a.names:
            ship(name, a.suffix)
        return
    if not a.compare:
        if not a.set and not a.dataset:
            sys.exit("ab-shipped: nothing to change (give --set or --dataset)")
        commands = [command_for(name, a.suffix, a.set, a.dataset) for name in a.names]
        for c in commands:
            print(shlex.join(c))
        if a.dry_run:
            return
        (ROOT / OUT).mkdir(parents=True, exist_ok=True)
        runs = []
        for name, c in zip(a.names, commands):
            log = open(ROOT / OUT / f"{name}_{a.suffix}.log", "w")
            runs.append(subprocess.Popen(c, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT))
        failed = [name for name, run in zip(a.names, runs) if run.wait() != 0]
        if failed:
            sys.exit(f"ab-shipped: training failed for {', '.join(failed)} (see {OUT}/NAME_{a.suffix}.log)")
    print("| material | change | held-out L0 new / shipped (dB) | mean | steps | per level new − shipped (L0..) "
          "| L0 train − held-out queries new / shipped |")
    print("|---|---|---|---|---|---|---|")
    for name in a.names:
        compare(name, a.suffix)


if __name__ == "__main__":
    main()
