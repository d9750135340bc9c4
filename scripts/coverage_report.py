#!/usr/bin/env python3
"""Line and toggle coverage of rtl/ from a Verilator coverage data file (verilator_coverage
--write). A point is one key of the file without its hierarchy: a line (or toggle bit) counts
as covered when any instance of its module reached it. Prints a table per rtl/ file, the
uncovered lines (--uncovered), and one total line:
    coverage: rtl/ line 97.1 % (1234/1271), toggle 91.0 % (5678/6240)
Usage: coverage_report.py merged.dat [--root DIR] [--uncovered]"""
import argparse
import collections
import os
import re

ap = argparse.ArgumentParser()
ap.add_argument("data")
ap.add_argument("--root", default=".")
ap.add_argument("--uncovered", action="store_true", help="list the uncovered lines per file")
a = ap.parse_args()
root = os.path.realpath(a.root)

points = {}  # (kind, file, line, rest) -> max count over instances
line_re = re.compile(r"^C '(.*)' (\d+)$")
with open(a.data, encoding="utf-8", errors="replace") as f:
    for text in f:
        m = line_re.match(text.rstrip("\n"))
        if not m:
            continue
        fields = dict(kv.split("\x02", 1) for kv in m.group(1).split("\x01") if "\x02" in kv)
        page = fields.get("page", "")
        kind = "line" if page.startswith("v_line") or page.startswith("v_branch") else "toggle" if page.startswith("v_toggle") else None
        if kind is None:
            continue
        path = os.path.realpath(fields.get("f", ""))
        if not path.startswith(os.path.join(root, "rtl") + os.sep):
            continue
        rel = os.path.relpath(path, root)
        key = (kind, rel, int(fields.get("l", 0)), fields.get("o", ""), fields.get("n", ""), page.split("/", 1)[-1])
        points[key] = max(points.get(key, 0), int(m.group(2)))

tot = collections.defaultdict(lambda: [0, 0])  # (file, kind) -> [hit, all]
missed = collections.defaultdict(set)
for (kind, rel, line, o, n, mod), count in points.items():
    t = tot[(rel, kind)]
    t[1] += 1
    if count > 0:
        t[0] += 1
    elif kind == "line":
        missed[rel].add(line)


def pct(h, n):
    return 100.0 * h / n if n else 100.0


files = sorted({rel for rel, _ in tot})
print(f"{'file':44s} {'line':>16s} {'toggle':>18s}")
for rel in files:
    lh, ln = tot[(rel, "line")]
    th, tn = tot[(rel, "toggle")]
    print(f"{rel:44s} {pct(lh, ln):6.1f} % {lh:4d}/{ln:<4d} {pct(th, tn):6.1f} % {th:5d}/{tn:<5d}")
    if a.uncovered and missed[rel]:
        print("    uncovered lines: " + ", ".join(str(x) for x in sorted(missed[rel])))
# Files of rtl/ that no simulated model contains (board tops with vendor primitives, ...).
absent = []
for d, _, names in os.walk(os.path.join(root, "rtl")):
    for name in names:
        rel = os.path.relpath(os.path.join(d, name), root)
        if name.endswith(".sv") and rel not in files:
            absent.append(rel)
if absent:
    print("not in any simulated model (no points): " + ", ".join(sorted(absent)))


def total(select):
    sums = {}
    for kind in ("line", "toggle"):
        h = sum(v[0] for (r, k), v in tot.items() if k == kind and select(r))
        n = sum(v[1] for (r, k), v in tot.items() if k == kind and select(r))
        sums[kind] = (h, n)
    return sums


core = total(lambda r: os.path.dirname(r) == "rtl")
print(f"core (rtl/*.sv): line {pct(*core['line']):.1f} %, toggle {pct(*core['toggle']):.1f} %")
t = total(lambda r: True)
(lh, ln), (th, tn) = t["line"], t["toggle"]
print(f"coverage: rtl/ line {pct(lh, ln):.1f} % ({lh}/{ln}), toggle {pct(th, tn):.1f} % ({th}/{tn})")
