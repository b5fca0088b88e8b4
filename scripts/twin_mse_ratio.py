#!/usr/bin/env python3
"""Mean squared error of a no-offset twin over its full model's, from the report's results.

    /usr/bin/python3 scripts/twin_mse_ratio.py [report/results.csv] [--full wool_twisted --twin wool_twisted_nooffset]

For the NeuMIP variant of both materials: the ratio of the sums of per-view MSE (from linear
PSNR, peak 1) over the plane views and over the sphere views, and the ratio at the report's two
plane means (its "mean" row). The material-quality issue asks for 2x.
"""
import argparse
import csv
import sys


def mse(psnr_db):
    return 10 ** (-float(psnr_db) / 10)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('results', nargs='?', default='report/results.csv')
    ap.add_argument('--full', default='wool_twisted')
    ap.add_argument('--twin', default='wool_twisted_nooffset')
    a = ap.parse_args()
    with open(a.results) as f:
        rows = [r for r in csv.DictReader(f) if r['variant'] == 'NeuMIP']
    by = {m: {(r['row'], r['view']): mse(r['psnr_linear_db']) for r in rows if r['material'] == m}
          for m in (a.full, a.twin)}
    for m, views in by.items():
        if not views:
            sys.exit(f'{a.results}: no NeuMIP rows of material {m}')
    for label, row in (('plane views', 'view'), ('sphere views', 'sphere'), ('plane means', 'mean')):
        keys = [k for k in by[a.full] if k[0] == row and k in by[a.twin]]
        if not keys:
            continue
        ratio = sum(by[a.twin][k] for k in keys) / sum(by[a.full][k] for k in keys)
        print(f'{label} ({len(keys)}): {a.twin} MSE / {a.full} MSE = {ratio:.2f}')


if __name__ == '__main__':
    main()
