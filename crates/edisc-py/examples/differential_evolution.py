"""A population search for low edge discrepancy sets: scipy's differential evolution over the
2N coordinates, each candidate scored by the exact edge discrepancy.

    python crates/edisc-py/examples/differential_evolution.py N SEED OUT.txt \
        [--popsize P] [--maxiter G] [--strategy S] [--mutation LO HI] [--recombination R]

Needs numpy, scipy and the `edisc` package (`pip install ./crates/edisc-py`). The objective is
`edisc.edge(points, engine="sweep", threads=1).value_f64`: the exact rational's nearest double,
so the search compares doubles (a heuristic; two sets whose exact values differ by less than an
ulp may be ranked either way), but the value written with the best set is the exact one, and
`edisc records --submit` re-evaluates it exactly. Reproducible for a given seed and scipy
version (`rng=SEED`; one worker and immediate updating, scipy's defaults). The best set is written as `x y` lines
with its exact value in a comment; the budget (evaluations, seconds) goes to standard output.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np
from scipy.optimize import differential_evolution

import edisc


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("n", type=int, help="number of points")
    ap.add_argument("seed", type=int, help="seed of scipy's generator")
    ap.add_argument("out", help="where the best set goes (x y per line)")
    ap.add_argument("--popsize", type=int, default=15, help="population = popsize * 2N")
    ap.add_argument("--maxiter", type=int, default=1000, help="generations")
    ap.add_argument("--strategy", default="best1bin")
    ap.add_argument("--mutation", type=float, nargs=2, default=(0.5, 1.0))
    ap.add_argument("--recombination", type=float, default=0.7)
    ap.add_argument("--init", default="latinhypercube", help="scipy's init (or 'sobol', 'halton', 'random')")
    args = ap.parse_args()

    n = args.n
    evaluations = 0

    def d(x: np.ndarray) -> float:
        nonlocal evaluations
        evaluations += 1
        return edisc.edge(x.reshape(n, 2), engine="sweep", threads=1).value_f64

    generation = 0

    def progress(intermediate_result) -> None:  # scipy >= 1.12 passes an OptimizeResult
        nonlocal generation
        generation += 1
        if generation % 100 == 0:
            print(f"generation {generation}: best {intermediate_result.fun:.7f}", file=sys.stderr)

    start = time.perf_counter()
    res = differential_evolution(
        d,
        bounds=[(0.0, 1.0)] * (2 * n),
        strategy=args.strategy,
        maxiter=args.maxiter,
        popsize=args.popsize,
        mutation=tuple(args.mutation),
        recombination=args.recombination,
        init=args.init,
        rng=args.seed,
        polish=False,
        tol=0.0,
        atol=0.0,
        callback=progress,
    )
    seconds = time.perf_counter() - start
    points = res.x.reshape(n, 2)
    exact = edisc.edge(points, engine="sweep", threads=1)
    with open(args.out, "w") as f:
        f.write(f"# differential evolution, N = {n}, seed {args.seed}: D = {exact.value} ~ {exact.value_f64:.7e}\n")
        for x, y in points:
            f.write(f"{float(x)!r} {float(y)!r}\n")
    print(
        f"N={n} seed={args.seed} D={exact.value_f64:.7f} exact={exact.value} "
        f"generations={res.nit} evaluations={evaluations} seconds={seconds:.1f}"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
