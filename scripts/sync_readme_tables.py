#!/usr/bin/env python3
"""Copies the report's tables into the README: each README table whose header row is also the
header row of a table in report/report.md is replaced by that table (rows as the report wrote
them), so the README's numbers are the last report's.

    /usr/bin/python3 scripts/sync_readme_tables.py [README.md] [report/report.md]
"""
import re
import sys


def tables(lines):
    """(first, end, header) of each Markdown table: a '|' row followed by a |---| row."""
    found, i = [], 0
    while i + 1 < len(lines):
        if lines[i].startswith('|') and re.match(r'^\|[-:| ]+\|$', lines[i + 1]):
            j = i
            while j < len(lines) and lines[j].startswith('|'):
                j += 1
            found.append((i, j, lines[i]))
            i = j
        else:
            i += 1
    return found


def main():
    readme_path = sys.argv[1] if len(sys.argv) > 1 else 'README.md'
    report_path = sys.argv[2] if len(sys.argv) > 2 else 'report/report.md'
    readme = open(readme_path).read().split('\n')
    report = open(report_path).read().split('\n')
    by_header = {}
    for first, end, header in tables(report):
        by_header.setdefault(header, report[first:end])
    replaced = 0
    for first, end, header in reversed(tables(readme)):  # from the end, so earlier indices hold
        if header in by_header:
            readme[first:end] = by_header[header]
            replaced += 1
    open(readme_path, 'w').write('\n'.join(readme))
    print(f'{readme_path}: {replaced} tables copied from {report_path}')


if __name__ == '__main__':
    main()
