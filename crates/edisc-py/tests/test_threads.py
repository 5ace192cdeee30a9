"""The GIL is released while an engine runs; Ctrl-C stops a long run within a second."""

import os
import signal
import threading
import time

import pytest

import edisc

PTS_6400 = edisc.generate("uniform", 6400, seed=1)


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


def run_6400():
    # The sweep: a few seconds, the same on every run (the bound engine takes milliseconds).
    edisc.edge(PTS_6400, engine="sweep", threads=1)


def serial_and_concurrent():
    """Seconds for two runs one after the other, and for two runs on two Python threads."""
    t = time.perf_counter()
    run_6400()
    run_6400()
    serial = time.perf_counter() - t
    threads = [threading.Thread(target=run_6400) for _ in range(2)]
    t = time.perf_counter()
    for th in threads:
        th.start()
    for th in threads:
        th.join()
    return serial, time.perf_counter() - t


def cores_we_get():
    """Cores this process gets now: CPU seconds per second of one call on two Rust threads,
    whose parallelism does not depend on the GIL."""
    wall, cpu = time.perf_counter(), time.process_time()
    edisc.edge(PTS_6400, engine="sweep", threads=2)
    return (time.process_time() - cpu) / (time.perf_counter() - wall)


def test_two_python_threads_take_well_under_twice_one():
    # Two runs on two threads against twice one run (two runs in a row, measured next to them
    # so that a change in the machine's load hits both). With the GIL held the ratio would be
    # 1; released, about 1/2 on two idle cores. A generous margin: under 0.8, i.e. two
    # threads take under 1.6 times one run. One retry, for a load spike.
    ratios = []
    for _ in range(2):
        serial, concurrent = serial_and_concurrent()
        ratios.append(concurrent / serial)
        print(
            f"one run {serial / 2:.2f} s, two threads {concurrent:.2f} s "
            f"({2 * concurrent / serial:.2f}x one run)"
        )
        if ratios[-1] < 0.8:
            return
    cores = cores_we_get()
    if cores < 1.6:
        # A shared machine (CPU divided between sessions): two threads cannot run faster
        # than one here whatever the GIL does; test_python_runs_while_an_engine_does still
        # shows the GIL is released.
        pytest.skip(f"this process gets {cores:.2f} cores now; the timing says nothing")
    assert min(ratios) < 0.8, (ratios, cores)


def interrupt_after(seconds):
    timer = threading.Timer(seconds, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    return timer


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals")
def test_ctrl_c_stops_a_long_sweep_within_a_second():
    pts = edisc.generate("uniform", 30_000, seed=3)  # about 70 s of sweeping on one core
    timer = interrupt_after(0.5)
    t = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        edisc.edge(pts, engine="sweep", threads=2)
    latency = time.perf_counter() - t - 0.5
    timer.join()
    assert latency < 1.0, latency
    # The sweep's threads stopped too: the process is idle afterwards.
    cpu = time.process_time()
    time.sleep(0.5)
    assert time.process_time() - cpu < 0.2


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals")
def test_ctrl_c_stops_a_long_bound_search_within_a_second():
    # Jittered points are among the bound engine's hardest: about 9 s of search on one core.
    pts = edisc.generate("jittered", 100_000, seed=3)
    timer = interrupt_after(0.5)
    t = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        edisc.edge(pts, engine="bound", threads=2)
    latency = time.perf_counter() - t - 0.5
    timer.join()
    assert latency < 1.0, latency
    # The search's threads stopped too (through its stop flag): the process is idle afterwards.
    cpu = time.process_time()
    time.sleep(0.5)
    assert time.process_time() - cpu < 0.2


@pytest.mark.skipif(threading.current_thread() is not threading.main_thread(), reason="signals")
def test_ctrl_c_returns_at_once_from_an_engine_that_cannot_stop():
    # The naive engine cannot stop early; the call returns and it finishes on its own thread.
    pts = edisc.generate("uniform", 500, seed=4)  # under a second of O(N^3)
    timer = interrupt_after(0.1)
    t = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        edisc.edge(pts, engine="naive")
    timer.join()
    assert time.perf_counter() - t < 1.0
