#!/usr/bin/env python3
"""Checks every CSV under a reproduction folder the way a pandas user would meet it.

For each table, read with Python's csv module: no comment lines; every column is of one kind
(integers, reals, or labels; empty cells are missing values, anything else a label); a real
column's header names its unit in brackets ("a [forcing amplitude]", "RR [1]"); a real column
without a unit whose every value is a whole number is an integer written as a real (a count, an
index, a code);
a label never looks like a number. Prints every violation with the file, column and line, and
exits 1 if there is one.
"""
import csv
import pathlib
import re
import sys


def kind(cell):
    if cell == "":
        return None
    if re.fullmatch(r"[+-]?\d+", cell):
        return "int"
    try:
        float(cell)
        return "real"
    except ValueError:
        return "label"


def check(path, rel):
    problems = []
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if not rows:
        return [f"{rel}: empty"]
    header, body = rows[0], rows[1:]
    for n, row in enumerate(rows, start=1):
        if row and row[0].startswith("#"):
            problems.append(f"{rel}:{n}: a comment line")
        if len(row) != len(header):
            problems.append(f"{rel}:{n}: {len(row)} cells, the header has {len(header)}")
    for c, name in enumerate(header):
        kinds = {}
        for n, row in enumerate(body, start=2):
            if c < len(row):
                k = kind(row[c])
                if k is not None:
                    kinds.setdefault(k, n)
        if "label" in kinds and len(kinds) > 1:
            problems.append(f"{rel}: column {name!r} mixes labels and numbers (line {kinds['label']})")
            continue
        if "real" in kinds and not re.search(r"\[[^\]]+\]$", name):
            values = [float(r[c]) for r in body if c < len(r) and r[c] != ""]
            if values and all(abs(v) < 2**53 and v == int(v) for v in values):
                problems.append(f"{rel}: column {name!r} holds whole numbers written as reals")
            else:
                problems.append(f"{rel}: real column {name!r} has no [unit]")
    return problems


def main():
    root = pathlib.Path(sys.argv[1])
    problems, tables = [], 0
    for path in sorted(root.rglob("*.csv")):
        tables += 1
        problems += check(path, path.relative_to(root).as_posix())
    for p in problems:
        print(p)
    print(f"{tables} tables checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
