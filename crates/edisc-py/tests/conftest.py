"""Shared fixtures: the `edisc` binary of the workspace, and point files for it."""

import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]


def _find_cli():
    env = os.environ.get("EDISC_BIN")
    if env:
        return Path(env)
    for profile in ("release", "debug"):
        p = ROOT / "target" / profile / "edisc"
        if p.exists():
            return p
    return None


@pytest.fixture(scope="session")
def cli():
    """Runs the `edisc` command; the tests that use it fail (not skip) without it."""
    exe = _find_cli()
    if exe is None or not exe.exists():
        pytest.fail(
            "the edisc binary is not built: run `cargo build --release -p edisc-cli` "
            "(or set EDISC_BIN)"
        )

    def run(*args, ok=True):
        p = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True)
        if ok and p.returncode != 0:
            raise AssertionError(f"edisc {' '.join(map(str, args))}: {p.stderr}")
        return p

    return run


def write_points(path, points):
    """A point file with coordinates that read back to the same binary64 values."""
    with open(path, "w") as f:
        for x, y in points:
            f.write(f"{float(x)!r} {float(y)!r}\n")
    return path
