#!/usr/bin/env python3
"""Held-out PSNR of trained materials against the same files at a git revision.

    /usr/bin/python3 scripts/compare_materials.py REV NAME...

Prints a Markdown table: level 0 and the mean over levels, now / at REV, the level-0 log RMSE,
the training steps, and the per-level differences, read from each materials/NAME.neumip/material.json.
"""
import json
import subprocess
import sys


def training(text):
    t = json.loads(text)['training']
    return t['validation']['psnr_db'], t['validation']['log_rmse'][0], t['iterations']


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    rev, names = sys.argv[1], sys.argv[2:]
    print('| material | L0 now / before | mean now / before | L0 log RMSE now / before | steps now / before '
          '| per level now − before (L0..L7) |')
    print('|---|---|---|---|---|---|')
    for name in names:
        path = f'materials/{name}.neumip/material.json'
        try:
            old = training(subprocess.check_output(['git', 'show', f'{rev}:{path}'], stderr=subprocess.PIPE))
        except subprocess.CalledProcessError as e:
            sys.exit(f'{path}: not in {rev}: {e.stderr.decode().strip()}')
        with open(path) as f:
            new = training(f.read())
        (pn, ln, sn), (po, lo, so) = new, old
        diffs = ' '.join('%+.2f' % (a - b) for a, b in zip(pn, po))
        steps = f'{sn:,} / {so:,}'.replace(',', ' ')
        print(f'| {name} | {pn[0]:.2f} / {po[0]:.2f} | {sum(pn) / len(pn):.2f} / {sum(po) / len(po):.2f} '
              f'| {ln:.4f} / {lo:.4f} | {steps} | {diffs} |')


if __name__ == '__main__':
    main()
