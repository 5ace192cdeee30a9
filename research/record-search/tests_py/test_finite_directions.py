"""`research/record-search/scripts/finite_directions.py`, the float exploration behind the
N = 16 lower-bound section of docs/records.md: its covering restatement of `D <= delta` agrees
with the exact engine, and its finite covering program admits every point set.

Needs the `edisc` Python package installed (it is the exact engine here), numpy, and scipy for
the last assertion; run from anywhere with
`python -m pytest research/record-search/tests_py`."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest

import edisc

SCRIPT = Path(__file__).resolve().parents[1] / "scripts" / "finite_directions.py"


@pytest.fixture(scope="module")
def fd():
    spec = importlib.util.spec_from_file_location("finite_directions", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def grid16():
    c = (np.arange(4) + 0.5) / 4
    return np.array([(x, y) for x in c for y in c])


def unit_normals(m):
    phi = 2 * np.pi * np.arange(m) / m
    return list(zip(np.cos(phi), np.sin(phi)))


@pytest.mark.parametrize("seed", [1, 2, 3, 0])
def test_the_covering_holds_at_the_exact_value_and_fails_just_below(fd, seed):
    pts = np.random.default_rng(seed).random((16, 2)) if seed else grid16()
    result = edisc.edge(pts)
    d = float(result.value)
    # D <= delta iff every half-plane of area (j-1)/N + delta holds j points.
    assert fd.covering_holds(pts, d + 1e-9, unit_normals(720))
    # Below D the covering fails, at the worst line's normal (one of its two senses).
    (ax, ay), (bx, by) = result.certificate["through"]
    nx, ny = np.array([ay - by, bx - ax]) / np.hypot(bx - ax, by - ay)
    assert not fd.covering_holds(pts, d - 1e-7, [(nx, ny), (-nx, -ny)])


def test_every_point_of_a_set_moves_to_a_kept_vertex(fd):
    pts = grid16()  # D = 1/8, so the covering at 0.13 holds
    h, vertices, hits = fd.covering_program(8, 0.13, 16)
    assert len(vertices) > len(hits) > 0
    inside = pts @ h[:, :2].T >= h[:, 2] - 1e-9
    assert np.all(inside.sum(0) >= h[:, 3])
    # Each point's hit set is contained in a kept vertex's: moving the points there keeps every
    # covering, so the program's minimum is at most 16.
    for row in inside:
        assert np.any(np.all(hits[:, row], axis=1))
    pytest.importorskip("scipy")
    assert fd.cover(8, 0.13, 60, 16).fun <= 16 + 1e-9
