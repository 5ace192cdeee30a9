"""The binding's overhead (conversion in, result out) against the engine's time.

    python crates/edisc-py/bench/overhead.py [--convert-only] [--engine E] [N ...]
        (default: engine "auto", the bound engine; N = 6400 100000)

For each N (uniform points, seed 1, float64 C array; also a float32 and a list input for the
conversion alone): `convert` is a call that converts the whole input and is then refused at once
(`edisc.verify(points, "{}")`: the points are read first, then the empty certificate is refused
in O(1)); `total` is one
`edisc.edge(points, engine=E)` call (on all cores) timed from Python, `engine` the engine's own
time inside it (`EdgeResult.seconds`), `overhead = total - engine` (conversion, the engine
thread's start, the result object); `out` reading the value, the certificate and `to_dict()`.
Prints a markdown table.
"""

import sys
import time

import numpy as np

import edisc


def best_of(k, f):
    times = []
    for _ in range(k):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def convert_only(points):
    # verify() converts the points first, then refuses this certificate in O(1).
    try:
        edisc.verify(points, "{}")
    except ValueError as e:
        assert "not a certificate" in str(e), e
    else:
        raise AssertionError("an empty certificate was accepted")


def main(sizes, convert_only_flag=False, engine="auto"):
    print("| N | convert (float64) | convert (float32) | convert (list) | total | engine | "
          "overhead | overhead / engine | out |")
    print("|---|---|---|---|---|---|---|---|---|")
    for n in sizes:
        pts = edisc.generate("uniform", n, seed=1)
        c64 = best_of(5, lambda: convert_only(pts))
        p32 = pts.astype(np.float32)
        c32 = best_of(5, lambda: convert_only(p32))
        as_list = pts.tolist()
        clist = best_of(3, lambda: convert_only(as_list))
        if convert_only_flag:
            print(f"| {n} | {c64 * 1e3:.2f} ms | {c32 * 1e3:.2f} ms | {clist * 1e3:.1f} ms | "
                  "| | | | |", flush=True)
            continue
        t = time.perf_counter()
        r = edisc.edge(pts, engine=engine)
        total = time.perf_counter() - t
        out = best_of(5, lambda: (r.value, r.certificate, r.to_dict()))
        over = total - r.seconds
        print(f"| {n} | {c64 * 1e3:.2f} ms | {c32 * 1e3:.2f} ms | {clist * 1e3:.1f} ms | "
              f"{total:.3f} s | {r.seconds:.3f} s | {over * 1e3:.2f} ms | "
              f"{100 * over / r.seconds:.3f} % | {out * 1e6:.0f} us |", flush=True)


if __name__ == "__main__":
    args = sys.argv[1:]
    only = "--convert-only" in args
    engine = "auto"
    if "--engine" in args:
        i = args.index("--engine")
        engine = args[i + 1]
        del args[i : i + 2]
    main([int(a) for a in args if a != "--convert-only"] or [6400, 100000], only, engine)
