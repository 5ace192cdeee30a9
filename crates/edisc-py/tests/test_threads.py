"""The GIL is released while an engine runs; Ctrl-C stops a long run within a second.

How much two Python threads gain from it is a measurement, not a test:
`python crates/edisc-py/bench/threads.py`."""

import os
import signal
import threading
import time

import pytest

import edisc

def test_python_runs_while_an_engine_does():
    # If the engine held the GIL, this thread could not count while it runs.
    pts = edisc.generate("uniform", 2000, seed=2)
    done = threading.Event()
    t = threading.Thread(
        target=lambda: (edisc.edge(pts, engine="sweep", threads=1), done.set())
    )
    t.start()
    counted = 0
    while not done.is_set():
        counted += 1
    t.join()
    assert counted > 10_000, counted


def interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals")
@pytest.mark.parametrize(
    "engine, pattern, n",
    [
        ("sweep", "uniform", 30_000),  # about 70 s of sweeping on one core
        # Jittered points are among the bound engine's hardest: about 9 s on one core.
        ("bound", "jittered", 100_000),
    ],
)
def test_ctrl_c_stops_a_long_run_within_a_second(engine, pattern, n):
    pts = edisc.generate(pattern, n, seed=3)
    timer = interrupt_after(0.5)
    t = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        edisc.edge(pts, engine=engine, threads=2)
    latency = time.perf_counter() - t - 0.5
    timer.join()
    assert latency < 1.0, latency
    # The engine's threads stopped too (through its stop flag): the process is idle afterwards.
    cpu = time.process_time()
    time.sleep(0.5)
    assert time.process_time() - cpu < 0.2


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals")
@pytest.mark.parametrize(
    "engine, n",
    [
        ("naive", 1_500),  # about 7 s of O(N^3)
        ("dual", 3_000),  # about 4 s of building and evaluating
    ],
)
def test_ctrl_c_stops_the_naive_and_dual_engines_too(engine, n):
    pts = edisc.generate("uniform", n, seed=4)
    timer = interrupt_after(0.3)
    t = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        edisc.edge(pts, engine=engine)
    timer.join()
    assert time.perf_counter() - t < 1.3
    # The engine stopped on its thread: the process is idle afterwards, not burning a core.
    cpu = time.process_time()
    time.sleep(1.0)
    assert time.process_time() - cpu < 0.2
