#!/usr/bin/env python3
"""Exploratory, in floats: two relaxations of the edge discrepancy that check finitely many
directions, for judging how far a lower-bound proof at N = 16 is (docs/records.md, "N = 16:
towards a lower bound"). Nothing here is exact and nothing here is a record: the numbers it
prints are floats, fit to steer, not to cite as values.

  relax K STEPS SEED[,SEED...] [N]
      Metropolis annealing of single-point moves on max_k D(theta_k), the largest error over the
      lines of K evenly spaced directions only. Seed -1 starts from data/records/nNNNNN.txt.
      Prints the relaxed value reached and that set's worst error over 4096 directions.
  cover M DELTA SECONDS [N]
      The covering integer program: D(P) <= DELTA iff every closed half-plane of area
      (j-1)/N + DELTA holds at least j points of P. With the half-planes of M evenly spaced
      normals only, a point anywhere can be moved to a vertex of the arrangement without
      leaving any half-plane, so min sum(x) over vertex multiplicities x, subject to the
      coverings, is a lower bound on the points any set with D <= DELTA needs. Prints the
      vertices kept (hit sets contained in another are dropped), the LP bound, and HiGHS's
      result within SECONDS (0: the LP only). A minimum above N would prove D > DELTA for every
      N-point set, if it were decided exactly; HiGHS decides in floats.

Needs numpy and scipy (the CI virtual environment has both).
"""
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]


def sum_cdf(s, a, b):
    """P(U[0,a] + U[0,b] <= s) for a >= b >= 0, elementwise."""
    if b < 1e-15:
        return np.clip(s / a, 0.0, 1.0)
    s = np.clip(s, 0.0, a + b)
    return np.where(
        s < b,
        s * s / (2 * a * b),
        np.where(s <= a, (s - b / 2) / a, 1 - (a + b - s) ** 2 / (2 * a * b)),
    )


def area_at_least(nx, ny, o):
    """Area of {x in [0,1]^2 : nx x + ny y >= o} for a unit normal, elementwise in o."""
    a, b = sorted((abs(nx), abs(ny)), reverse=True)
    return 1.0 - sum_cdf(np.asarray(o) - (min(0.0, nx) + min(0.0, ny)), a, b)


def direction_error(points, theta):
    """D(theta): the largest error over the lines with normal (cos theta, sin theta)."""
    c, s = np.cos(theta), np.sin(theta)
    area = 1.0 - area_at_least(c, s, np.sort(points[:, 0] * c + points[:, 1] * s))
    n = len(points)
    below = np.arange(1, n + 1) / n
    return max(np.max(np.abs(below - area)), np.max(np.abs(below - 1 / n - area)))


def directions(k):
    return np.arange(k) * np.pi / k


def relaxed_error(points, thetas):
    return max(direction_error(points, t) for t in thetas)


def relax(k, steps, seeds, n):
    thetas, fine = directions(k), directions(4096)
    for seed in seeds:
        rng = np.random.default_rng(abs(seed))
        if seed < 0:
            points = np.loadtxt(ROOT / f"data/records/n{n:05d}.txt")
            t0 = 1e-4
        else:
            points = rng.random((n, 2))
            t0 = 3e-3
        t1, sigma0, sigma1 = 1e-6, 0.05, 1e-3
        d = relaxed_error(points, thetas)
        best, best_points = d, points.copy()
        for step in range(steps):
            f = step / steps
            temperature = t0 * (t1 / t0) ** f
            sigma = sigma0 * (sigma1 / sigma0) ** f
            moved = points.copy()
            j = rng.integers(n)
            moved[j] = np.clip(moved[j] + rng.normal(0.0, sigma, 2), 0.0, 1.0)
            e = relaxed_error(moved, thetas)
            if e <= d or rng.random() < np.exp((d - e) / temperature):
                points, d = moved, e
                if d < best:
                    best, best_points = d, points.copy()
        print(f"K={k} seed={seed} steps={steps} relaxed={best:.6f} "
              f"all_directions={relaxed_error(best_points, fine):.6f}", flush=True)


def half_planes(m, delta, n):
    """Rows (nx, ny, o, j): the half-plane n.x >= o of area (j-1)/n + delta (rounded up)."""
    rows = []
    for i in range(m):
        phi = 2 * np.pi * i / m
        nx, ny = np.cos(phi), np.sin(phi)
        for j in range(1, n + 1):
            area = (j - 1) / n + delta
            if area > 1:
                break
            lo, hi = min(0.0, nx) + min(0.0, ny), max(0.0, nx) + max(0.0, ny)
            for _ in range(80):
                mid = (lo + hi) / 2
                lo, hi = (mid, hi) if area_at_least(nx, ny, mid) >= area else (lo, mid)
            rows.append((nx, ny, lo, j))
    return np.array(rows)


def vertices(h):
    """The arrangement's vertices in the square: line pairs, lines with the sides, corners."""
    a, b, c = h[:, 0], h[:, 1], h[:, 2]
    i, j = np.triu_indices(len(h), 1)
    det = a[i] * b[j] - a[j] * b[i]
    i, j, det = i[abs(det) > 1e-12], j[abs(det) > 1e-12], det[abs(det) > 1e-12]
    found = [np.stack([(c[i] * b[j] - c[j] * b[i]) / det, (a[i] * c[j] - a[j] * c[i]) / det], 1)]
    for side in (0.0, 1.0):
        ok = abs(b) > 1e-12
        found.append(np.stack([np.full(ok.sum(), side), (c[ok] - a[ok] * side) / b[ok]], 1))
        ok = abs(a) > 1e-12
        found.append(np.stack([(c[ok] - b[ok] * side) / a[ok], np.full(ok.sum(), side)], 1))
    found.append(np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]))
    p = np.concatenate(found)
    inside = np.all((p >= -1e-12) & (p <= 1 + 1e-12), axis=1)
    return np.clip(p[inside], 0.0, 1.0)


def maximal_hit_sets(hits):
    """The distinct rows of a boolean matrix that are not contained in another row."""
    hits = np.unique(hits, axis=0)
    hits = hits[np.argsort(-hits.sum(1), kind="stable")]
    packed = np.packbits(hits, axis=1)
    maximal = np.empty_like(packed)
    kept = []
    for i, row in enumerate(packed):
        # rows come by decreasing size, so only a kept row can contain this one
        if not np.any(np.all((maximal[: len(kept)] & row) == row, axis=1)):
            maximal[len(kept)] = row
            kept.append(i)
    return hits[kept]


def covering_holds(points, delta, normals):
    """Whether every closed half-plane of area (j-1)/N + delta, for each of the given unit
    normals, holds j points: the j-th largest projection cuts off at most that area."""
    n = len(points)
    target = np.arange(n) / n + delta
    for nx, ny in normals:
        cut = area_at_least(nx, ny, np.sort(points @ np.array([nx, ny]))[::-1])
        if np.any((target <= 1) & (cut > target)):
            return False
    return True


def covering_program(m, delta, n):
    """(half-planes, hit sets): the rows of `half_planes` and, for each vertex kept, which of
    them it lies in (a boolean row); every other vertex's hit set is contained in a kept one."""
    h = half_planes(m, delta, n)
    p = vertices(h)
    return h, p, maximal_hit_sets(p @ h[:, :2].T >= h[:, 2] - 1e-9)


def cover(m, delta, seconds, n):
    from scipy.optimize import Bounds, LinearConstraint, linprog, milp
    from scipy.sparse import csr_matrix

    start = time.time()
    h, p, hits = covering_program(m, delta, n)
    matrix = csr_matrix(hits.T.astype(float))
    print(f"M={m} delta={delta} half_planes={len(h)} vertices={len(p)} kept={len(hits)} "
          f"({time.time() - start:.1f} s)", flush=True)
    lp = linprog(np.ones(len(hits)), A_ub=-matrix, b_ub=-h[:, 3], bounds=(0, None),
                 method="highs")
    print(f"LP bound {lp.fun:.4f} ({time.time() - start:.1f} s)", flush=True)
    if seconds > 0:
        res = milp(np.ones(len(hits)), integrality=np.ones(len(hits)),
                   constraints=LinearConstraint(matrix, lb=h[:, 3], ub=np.inf),
                   bounds=Bounds(0, n + 1), options={"time_limit": seconds})
        print(f"HiGHS: {res.message} incumbent {res.fun} bound {res.mip_dual_bound} "
              f"({time.time() - start:.1f} s)", flush=True)
        return res
    return lp


def main(argv):
    if len(argv) >= 4 and argv[0] == "relax":
        n = int(argv[4]) if len(argv) > 4 else 16
        relax(int(argv[1]), int(argv[2]), [int(s) for s in argv[3].split(",")], n)
    elif len(argv) >= 4 and argv[0] == "cover":
        n = int(argv[4]) if len(argv) > 4 else 16
        cover(int(argv[1]), float(argv[2]), float(argv[3]), n)
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
