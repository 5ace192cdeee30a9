"""The README's Python example runs as written, and says what it claims."""

import re
from fractions import Fraction

import pytest

from conftest import ROOT


def test_the_readme_example_runs(tmp_path, monkeypatch):
    pytest.importorskip("scipy")
    # The example writes a proof file in the working directory.
    monkeypatch.chdir(tmp_path)
    text = (ROOT / "README.md").read_text()
    section = text.split("## Python\n", 1)[1].split("\n## ", 1)[0]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    ns = {}
    exec(compile(code, "README.md", "exec"), ns)
    r, pts, s = ns["r"], ns["pts"], ns["s"]
    assert isinstance(r.value, Fraction) and r.exact
    assert ns["edisc"].verify(pts, r)["value"] == r.value
    p = ns["p"]
    assert p.proof["file"] == "pts.proof" and (tmp_path / "pts.proof").exists()
    assert ns["edisc"].verify(pts, p, proof="pts.proof")["maximal"]
    theirs = ns["qmc"].discrepancy(pts, method="L2-star")
    assert abs(s["l2-star"]["value_f64"] - theirs) < 1e-9
