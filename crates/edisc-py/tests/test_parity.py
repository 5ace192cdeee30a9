"""The option cases of tests/parity/cases.json through both front ends: the same acceptance,
the same message (options named as each front end names them), the same JSON for the same run.

The CLI half of the table also runs in the Rust suite (crates/edisc-cli/tests/parity.rs)."""

import json
import re
from pathlib import Path

import pytest

import edisc
from conftest import ROOT, write_points

TABLE = json.loads((ROOT / "tests" / "parity" / "cases.json").read_text())
OPTIONS = TABLE["options"]
CASES = TABLE["cases"]


def render(template, front, subst):
    """A case's message as `front` ("cli" or "py") words it."""

    def name(m):
        body = m.group(1)
        key, sep, value = body.partition("=")
        cli_name, py_name = OPTIONS[key]
        if not sep:
            return cli_name if front == "cli" else py_name
        if front == "py":
            return f"{py_name}={value}"
        value = value.strip("'")
        return value if cli_name == "" else f"{cli_name} {value}"

    text = re.sub(r"\{([a-z_]+(?:=[^}]*)?)\}", name, template)
    for k, v in subst.items():
        text = text.replace(k, v)
    return text


def substitute(value, subst):
    if isinstance(value, str):
        for k, v in subst.items():
            value = value.replace(k, v)
    return value


def cli_args(case, files):
    """The command line of a case."""
    args = {k: substitute(v, files) for k, v in case["args"].items()}
    points = substitute(case.get("points", "$POINTS"), files)
    cmd = case["command"]
    if cmd == "gen":
        line = ["gen", args.pop("pattern"), "-n", str(args.pop("n"))]
    elif cmd == "verify":
        cert = substitute(case.get("certificate", "$CERT"), files)
        return ["verify", points, cert]
    else:
        line = [cmd, points]
    if cmd in ("edge", "star", "profile"):
        line += ["--json"]
    if cmd == "edge":
        line += ["-q"]
    for key, value in args.items():
        flag = OPTIONS[key][0]
        if value is True:
            line.append(flag)
        elif isinstance(value, list):
            sep = "/" if key == "shard" else ","
            line.append(f"{flag}={sep.join(map(str, value))}")
        else:
            line.append(f"{flag}={value}")
    return line


def py_call(case, files):
    """Runs a case through Python; its result."""
    args = {OPTIONS[k][1]: substitute(v, files) for k, v in case["args"].items()}
    if "shard" in args:
        args["shard"] = tuple(args["shard"])
    points = substitute(case.get("points", "$POINTS"), files)
    cmd = case["command"]
    if cmd == "edge":
        return edisc.edge(points, **args)
    if cmd == "gen":
        return edisc.generate(args.pop("pattern"), args.pop("n"), **args)
    if cmd == "star":
        return edisc.star(points, **args)
    if cmd == "profile":
        return edisc.profile(points, **args)
    cert = substitute(case.get("certificate", "$CERT"), files)
    return edisc.verify(points, cert)


@pytest.fixture
def files(tmp_path, cli):
    points = write_points(tmp_path / "points.txt", TABLE["points"])
    cert = tmp_path / "cert.json"
    cert.write_text(cli("edge", points, "--json", "-q").stdout)
    return {
        "$POINTS": points,
        "$CERT": cert,
        "$PROOF": str(tmp_path / "run.proof"),
        "$MISSING": str(tmp_path / "missing.txt"),
    }


def case_id(case):
    return case["command"] + " " + json.dumps(case["args"], separators=(",", "="))


@pytest.mark.parametrize("case", CASES, ids=[case_id(c) for c in CASES])
def test_both_front_ends_agree(case, files, cli):
    files = {k: str(v) for k, v in files.items()}
    out = cli(*cli_args(case, files), ok=False)
    refused = "message" in case or case.get("syntax") or "error" in case
    if not refused:
        assert out.returncode == 0, out.stderr
        result = py_call(case, files)
        if case["command"] == "edge" and not case.get("timing"):
            ours, theirs = result.to_dict(), json.loads(out.stdout)
            for key in ("n", "engine", "exact", "value", "certificate", "shard", "below_lower_bound"):
                assert ours.get(key) == theirs.get(key), key
        if case["command"] == "gen":
            lines = out.stdout.split()
            assert [float(v) for v in lines] == [float(v) for row in result for v in row]
        return
    assert out.returncode == 2, (out.returncode, out.stderr)
    expected = (OSError,) if case.get("error") == "os" else (ValueError,)
    with pytest.raises(expected) as raised:
        py_call(case, files)
    if "message" in case:
        assert out.stderr.strip().splitlines()[-1] == "edisc: " + render(
            case["message"], "cli", files
        )
        assert str(raised.value) == render(case["message"], "py", files)
