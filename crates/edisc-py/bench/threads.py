"""Two engine calls on two Python threads against the same two calls one after the other.

    python crates/edisc-py/bench/threads.py [N] [ROUNDS]   (default N = 6400 uniform points, 3)

With the GIL held during the engine the ratio (two threads / two in a row) would be about 1;
released, about 1/2 on two idle cores. `cores` is what this process gets now (CPU seconds per
second of one call on two Rust threads, whose parallelism does not depend on the GIL): on a
shared machine with under 2 cores free the ratio cannot approach 1/2 whatever the GIL does.
The engine is the sweep (a few seconds at 6400, the same on every run).
"""

import sys
import threading
import time

import edisc


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 6400
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    pts = edisc.generate("uniform", n, seed=1)

    def run():
        edisc.edge(pts, engine="sweep", threads=1)

    print("| round | one run s | two threads s | ratio | cores |")
    print("|---|---|---|---|---|")
    for r in range(rounds):
        t = time.perf_counter()
        run()
        run()
        serial = time.perf_counter() - t
        threads = [threading.Thread(target=run) for _ in range(2)]
        t = time.perf_counter()
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        concurrent = time.perf_counter() - t
        wall, cpu = time.perf_counter(), time.process_time()
        edisc.edge(pts, engine="sweep", threads=2)
        cores = (time.process_time() - cpu) / (time.perf_counter() - wall)
        print(
            f"| {r + 1} | {serial / 2:.2f} | {concurrent:.2f} | "
            f"{concurrent / serial:.2f} | {cores:.2f} |"
        )


if __name__ == "__main__":
    main()
