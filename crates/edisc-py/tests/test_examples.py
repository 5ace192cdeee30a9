"""The examples in `crates/edisc-py/examples` run, and what they write is what they claim."""

import re
import subprocess
import sys
from fractions import Fraction

import numpy as np
import pytest

import edisc
from conftest import ROOT

EXAMPLES = ROOT / "crates" / "edisc-py" / "examples"


def test_differential_evolution_writes_its_best_set_with_the_exact_value(tmp_path):
    pytest.importorskip("scipy")
    out = tmp_path / "best.txt"
    args = [sys.executable, str(EXAMPLES / "differential_evolution.py"), "6", "3", str(out)]
    run = subprocess.run(args + ["--maxiter", "4", "--popsize", "3"], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    # 4 generations of 3 * 12 members, plus the initial population.
    assert "generations=4 evaluations=180 " in run.stdout, run.stdout
    header = out.read_text().splitlines()[0]
    claimed = Fraction(re.search(r"D = (\d+/\d+)", header).group(1))
    pts = np.loadtxt(out)
    assert pts.shape == (6, 2)
    assert edisc.edge(pts, engine="sweep").value == claimed
    assert edisc.edge(pts, engine="bound").value == claimed
    # The same seed gives the same set.
    again = tmp_path / "again.txt"
    args[-1] = str(again)
    subprocess.run(args + ["--maxiter", "4", "--popsize", "3"], check=True, capture_output=True)
    assert again.read_text() == out.read_text()
