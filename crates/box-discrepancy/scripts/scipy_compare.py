#!/usr/bin/env python3
"""SciPy's qmc.discrepancy against the exact values of `edisc star --json`.

Usage: scipy_compare.py POINTS_FILE [--edisc PATH] [--methods CD,WD,MD,L2-star]

Reads the point file (one "x y" per line, '#' comments), runs `edisc star FILE --json`
(exact squares as "p/q") and scipy.stats.qmc.discrepancy on the same binary64 values, and
prints for each method: SciPy's value, ours, SciPy's relative error against our exact value,
and SciPy's time. SciPy returns the squares for CD, WD and MD and T itself for L2-star; the
comparison is made on what SciPy returns. Needs numpy and scipy (e.g. in a venv).
"""
import argparse
import json
import subprocess
import sys
import time
from fractions import Fraction

import numpy as np
from scipy.stats import qmc


def read_points(path):
    pts = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].replace(",", " ").split()
            if line:
                pts.append((float(line[0]), float(line[1])))
    return np.array(pts, dtype=np.float64)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("points")
    ap.add_argument("--edisc", default="target/release/edisc")
    ap.add_argument("--methods", default="CD,WD,MD,L2-star")
    a = ap.parse_args()
    x = read_points(a.points)
    t0 = time.perf_counter()
    out = subprocess.run(
        [a.edisc, "star", a.points, "--json", "--quiet",
         "--measure", "l2-star,centered,wraparound,mixture"],
        check=True, capture_output=True, text=True)
    ours_time = time.perf_counter() - t0
    ours = json.loads(out.stdout)
    # What SciPy returns, exactly: the squares for CD, WD, MD; T (a square root) for L2-star.
    exact = {
        "CD": Fraction(ours["centered_squared"]),
        "WD": Fraction(ours["wraparound_squared"]),
        "MD": Fraction(ours["mixture_squared"]),
        "L2-star": None,
    }
    print(f"N = {len(x)}; edisc star (four measures, exact) in {ours_time:.2f} s")
    print(f"{'method':8} {'scipy':>24} {'edisc (exact, rounded)':>24} {'rel. error':>10} {'scipy s':>8}")
    for m in a.methods.split(","):
        t0 = time.perf_counter()
        s = float(qmc.discrepancy(x, method=m))
        dt = time.perf_counter() - t0
        if m == "L2-star":
            # T = sqrt(T^2): compare squares exactly, halve the relative error (first order).
            sq = Fraction(ours["l2_squared"])
            rel = abs(Fraction(s) ** 2 - sq) / sq / 2
            mine = ours["l2"]
        else:
            rel = abs(Fraction(s) - exact[m]) / exact[m]
            mine = float(exact[m])
        print(f"{m:8} {s:24.17e} {mine:24.17e} {float(rel):10.2e} {dt:8.2f}")


if __name__ == "__main__":
    sys.exit(main())
