"""Proofs of maximality: written by edisc.edge(proof=...), replayed by edisc.verify(proof=...),
refused where the search cannot finish, and the same files as the CLI's."""

import json
from fractions import Fraction
from pathlib import Path

import pytest

import edisc
from conftest import write_points


@pytest.fixture(scope="module")
def pts():
    return edisc.generate("jittered", 200, seed=7)


@pytest.fixture(scope="module")
def proven(pts, tmp_path_factory):
    """A bound result with its proof written to a file."""
    path = tmp_path_factory.mktemp("proof") / "d.proof"
    return edisc.edge(pts, proof=path), path


def test_the_proof_is_written_and_replays(pts, proven):
    r, path = proven
    assert r.engine == "bound" and r.exact
    assert r.proof["file"] == str(path)
    assert r.proof["bytes"] == path.stat().st_size > 0
    assert r.proof["cells"] > 0 and r.proof["write_seconds"] >= 0
    # The JSON has the CLI's "proof" object, the same as the attribute.
    assert r.to_dict()["proof"] == r.proof
    ok = edisc.verify(pts, r, proof=path)
    assert ok["value"] == r.value and ok["maximal"] is True
    replay = ok["proof"]
    assert replay["cells"] == r.proof["cells"]
    assert replay["leaves"] > 0 and replay["dropped"] > 0 and replay["leaf_lines"] >= 0
    assert replay["seconds"] >= 0
    # A str path, the file's bytes and a bytearray replay alike.
    for given in (str(path), path.read_bytes(), bytearray(path.read_bytes())):
        assert edisc.verify(pts, r, proof=given)["proof"]["cells"] == replay["cells"]


def test_a_proof_over_the_replay_budget_is_refused(pts, proven):
    r, path = proven
    work = edisc.verify(pts, r, proof=path)["proof"]["leaf_work"]
    assert work > 0
    assert edisc.verify(pts, r, proof=path, max_replay=work)["maximal"] is True
    with pytest.raises(edisc.ProofError, match="not replayed: .*--max-replay"):
        edisc.verify(pts, r, proof=path, max_replay=work // 2)


def test_without_a_proof_verify_proves_only_the_lower_bound(pts, proven):
    r, _ = proven
    ok = edisc.verify(pts, r)
    assert ok["maximal"] is False and ok["proof"] is None
    assert edisc.edge(pts).proof is None
    assert "proof" not in edisc.edge(pts).to_dict()


def test_the_proof_of_other_points_is_refused(pts, proven):
    r, path = proven
    # As many points, so the refusal is the hash's, not the count's.
    other = edisc.generate("jittered", len(pts), seed=8)
    theirs = edisc.edge(other)
    with pytest.raises(edisc.ProofError, match="another point set") as e:
        edisc.verify(other, theirs, proof=path)
    assert isinstance(e.value, edisc.VerificationError)
    assert len(e.value.mismatches) == 1 and "SHA-256" in e.value.mismatches[0]
    assert str(path) in str(e.value)


def test_a_truncated_proof_is_refused(pts, proven):
    r, path = proven
    data = path.read_bytes()
    for cut in (len(data) - 1, len(data) // 2, 10):
        with pytest.raises(edisc.ProofError, match="the proof does not hold: not a readable"):
            edisc.verify(pts, r, proof=data[:cut])


def test_a_certificate_that_fails_is_reported_before_the_proof(pts, proven):
    r, path = proven
    d = r.to_dict()
    d["certificate"]["count"] += 1
    with pytest.raises(edisc.VerificationError) as e:
        edisc.verify(pts, d, proof=path)
    assert not isinstance(e.value, edisc.ProofError)


def test_a_missing_proof_file_is_an_os_error(pts, proven, tmp_path):
    r, _ = proven
    missing = tmp_path / "nothing.proof"
    with pytest.raises(FileNotFoundError, match="cannot read the proof") as e:
        edisc.verify(pts, r, proof=missing)
    assert e.value.filename == str(missing)
    with pytest.raises(TypeError, match="neither a path"):
        edisc.verify(pts, r, proof=3)


def test_an_unwritable_proof_path_is_an_os_error(pts, tmp_path):
    where = tmp_path / "no-such-dir" / "d.proof"
    with pytest.raises(FileNotFoundError, match="cannot write the proof"):
        edisc.edge(pts, proof=where)


@pytest.mark.parametrize("engine", ["sweep", "dual", "naive", "float"])
def test_a_proof_is_refused_with_other_engines(pts, tmp_path, engine):
    out = tmp_path / "d.proof"
    with pytest.raises(ValueError, match=f"proof applies only to the bound engine, not to engine='{engine}'"):
        edisc.edge(pts, engine=engine, proof=out)
    assert not out.exists()


@pytest.mark.parametrize("engine", ["auto", "bound"])
def test_a_proof_is_refused_with_a_time_limit(pts, tmp_path, engine):
    out = tmp_path / "d.proof"
    with pytest.raises(ValueError, match="whole search .* time_limit=10"):
        edisc.edge(pts, engine=engine, time_limit=10.0, proof=out)
    assert not out.exists()


def test_the_cli_replays_the_proof_python_wrote(cli, pts, proven, tmp_path):
    r, path = proven
    points = write_points(tmp_path / "p.txt", pts)
    cert = tmp_path / "cert.json"
    cert.write_text(r.to_json())
    out = cli("verify", points, cert, "--proof", path).stdout
    assert out.startswith("ok:")
    assert f"replayed {r.proof['cells']} cells" in out
    assert "this proves D = " in out
    # And refuses it for other points, as Python does.
    other = edisc.generate("jittered", len(pts), seed=8)
    theirs = tmp_path / "other.json"
    theirs.write_text(edisc.edge(other).to_json())
    bad = cli("verify", write_points(tmp_path / "o.txt", other), theirs, "--proof", path, ok=False)
    assert bad.returncode != 0 and "another point set" in bad.stderr


def test_python_replays_the_proof_the_cli_wrote(cli, pts, tmp_path):
    points = write_points(tmp_path / "p.txt", pts)
    out = tmp_path / "cli.proof"
    text = cli("edge", points, "--engine", "bound", "--proof", out, "--json", "-q").stdout
    theirs = json.loads(text)
    ok = edisc.verify(pts, text, proof=out)
    assert ok["maximal"] and ok["value"] == Fraction(theirs["value"])
    assert ok["proof"]["cells"] == theirs["proof"]["cells"]
    # The "proof" objects have the same fields, and on one thread the same tree.
    ours = edisc.edge(pts, threads=1, proof=tmp_path / "py.proof")
    one = json.loads(
        cli("edge", points, "--engine", "bound", "--threads", "1", "--proof", out, "--json", "-q")
        .stdout
    )
    assert set(ours.proof) == set(one["proof"])
    assert ours.proof["file"] == str(tmp_path / "py.proof") and one["proof"]["file"] == str(out)
    assert Path(ours.proof["file"]).read_bytes() == out.read_bytes()
