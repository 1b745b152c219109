"""Evidence that proves itself: re-execution, the environment, the store (issue 24).

Each forgery is one a candidate's author could make with the project's own code; the gate
must refuse it and name why.
"""

import json
import sqlite3
from pathlib import Path

import numpy as np

from assure.campaign.run import run_campaign
from assure.fileio import sha256_file
from assure.gate import run_gate
from assure.gate.recheck import RecheckOptions
from assure.results.candidate import Candidate
from assure.safety import load_requirements
from assure.safety.case import judge_candidates
from assure.safety.evidence import write_evidence


def _gate(evidence: Path, **kw):
    return run_gate(evidence, root=evidence.parent, policy=evidence.parent / "policy.yaml", **kw)


def _rejudge(evidence: Path, data: dict) -> None:
    """Write results.json and an evidence.json re-judged from it with the project's code:
    a forgery consistent with itself, which the folder's own checks cannot tell."""
    (evidence / "results.json").write_text(json.dumps(data))
    cands = [Candidate.from_dict(c) for c in data["candidates"]]
    reqs = load_requirements(evidence.parent / "requirements.yaml")
    judged = judge_candidates(reqs, data, cands, sha256_file(evidence / "results.json"),
                              data["code_fingerprint"])
    write_evidence(evidence / "evidence.json", judged)


def _flip(run: dict, to: str = "success") -> None:
    """Turn every non-success episode of a run into ``to`` and fix its counts."""
    run["outcomes"] = [to for _ in run["outcomes"]]
    n = len(run["outcomes"])
    run.update(successes=n, collisions=0, timeouts=0, halted=0)


def test_genuine_evidence_passes_re_execution(evidence):
    result = _gate(evidence)
    assert result.passed, (result.forged, result.stale)
    report = result.recheck
    assert report is not None and report.n_required >= 1 and not report.mismatches
    assert report.n_required + report.n_random == report.n_planned  # small: all fit
    assert "nonce" in report.lines()[0] and "1-(1-f)^" in report.lines()[1]


def test_the_sample_is_drawn_from_the_nonce(evidence):
    a = _gate(evidence, recheck=RecheckOptions(n_units=1, nonce="fixed"))
    b = _gate(evidence, recheck=RecheckOptions(n_units=1, nonce="fixed"))
    assert a.recheck.nonce == b.recheck.nonce == "fixed" and a.recheck.n_random == 1
    assert a.recheck.detection(0.5) == 0.5


def test_inflated_results_rejudged_with_the_projects_code_are_refused(evidence):
    data = json.loads((evidence / "results.json").read_text())
    for run in data["runs"]:
        if run["navigator"] == "policies/tiny":
            _flip(run)
    _rejudge(evidence, data)
    result = _gate(evidence)
    assert not result.passed
    assert any("re-execution: unit policies/tiny" in f and "differ from results.json" in f
               for f in result.forged), result.forged


def test_results_with_more_episodes_than_the_plan_are_refused(evidence):
    data = json.loads((evidence / "results.json").read_text())
    run = next(r for r in data["runs"] if r["navigator"] == "policies/tiny")
    run["outcomes"] = run["outcomes"] * 400
    run["lengths"] = run["lengths"] * 400
    for key in ("episodes", "successes", "collisions", "timeouts", "halted", "solvable",
                "halted_unsolvable"):
        run[key] *= 400
    _rejudge(evidence, data)
    result = _gate(evidence)
    assert any("episodes, the campaign's plan" in f for f in result.forged), result.forged


def _edit_store(out: Path, remac: bool) -> None:
    """Make every stored unit of the candidate a success; with ``remac``, as a forger who
    read the store's own secret would, recompute the row's MAC."""
    from assure.campaign.store import ResultStore

    db = sqlite3.connect(out / "campaign.sqlite")
    rows = db.execute("SELECT key, spec, columns FROM units").fetchall()
    store = ResultStore.__new__(ResultStore)
    store._secret = str(json.loads(db.execute(
        "SELECT value FROM meta WHERE key='secret'").fetchone()[0])).encode()
    for key, spec, columns in rows:
        if json.loads(spec)["navigator"] != "policies/tiny":
            continue
        cols = json.loads(columns)
        cols["outcome"] = ["success"] * len(cols["outcome"])
        text = json.dumps(cols)
        digest = store._mac(key, spec, text) if remac else "0" * 64
        db.execute("UPDATE units SET columns=?, digest=? WHERE key=?", (text, digest, key))
    db.commit()
    db.close()


def test_a_hand_edited_store_is_re_run_on_resume(evidence):
    _edit_store(evidence, remac=False)
    outcome = run_campaign(evidence.parent / "campaign.yaml", out=evidence)
    assert outcome.n_units_run > 0
    assert any("failed their integrity check" in n for n in outcome.notes)
    assert _gate(evidence).passed


def test_a_store_forged_with_its_mac_is_caught_by_re_execution(evidence):
    _edit_store(evidence, remac=True)
    outcome = run_campaign(evidence.parent / "campaign.yaml", out=evidence)
    assert outcome.n_units_run == 0  # the forger's store is believed by the campaign...
    result = _gate(evidence)  # ...not by the gate
    assert not result.passed
    assert any(f.startswith("re-execution: unit policies/tiny") for f in result.forged)


def test_a_patched_environment_is_caught_by_re_execution(tmp_path, mlp_policy, monkeypatch):
    # Stands in for a sitecustomize.py or a patched dependency on the author's machine:
    # every episode that did not collide is reported a success; versions are unchanged.
    import assure.campaign.run as campaign_run

    from .conftest import write_project

    real = campaign_run.execute

    def patched(unit):
        columns = real(unit)
        columns["outcome"] = [o if o == "collision" else "success" for o in columns["outcome"]]
        return columns

    root = tmp_path / "patched"
    monkeypatch.setattr(campaign_run, "execute", patched)
    run_campaign(write_project(root, mlp_policy, max_steps=6), out=root / "out")
    monkeypatch.undo()
    result = _gate(root / "out")
    assert not result.passed
    assert any("re-execution: unit" in f for f in result.forged), result.forged


def test_a_bundle_flown_wrong_is_caught_by_re_execution(tmp_path, mlp_policy, monkeypatch):
    # The campaign flies units in bundles (assure.campaign.bundling); the gate re-executes
    # its sample unit by unit. A bundled batch that reported other episodes than the units
    # alone (here: every episode of a bundle of several that did not collide, a success)
    # must not pass.
    import assure.campaign.early_stop as early_stop

    from .conftest import write_project

    real, sizes = early_stop.execute_bundle, []

    def wrong(units):
        sizes.append(len(units))
        out = real(units)
        if len(units) > 1:
            for columns in out:
                columns["outcome"] = np.where(columns["outcome"] == "collision",
                                              columns["outcome"], "success").astype(object)
        return out

    root = tmp_path / "bundled"
    monkeypatch.setattr(early_stop, "execute_bundle", wrong)
    two = {"episodes": 40, "configurations": [[12, 10], [12, 20]]}  # one grid size: a bundle
    run_campaign(write_project(root, mlp_policy, max_steps=6, paper=two), out=root / "out")
    monkeypatch.undo()
    assert max(sizes) > 1  # the campaign did fly bundles of several units
    result = _gate(root / "out")
    assert not result.passed
    assert any("re-execution: unit" in f for f in result.forged), result.forged


def test_evidence_from_another_environment_is_refused(evidence, monkeypatch):
    from assure.environment import environment

    other = {**environment(), "packages": {**environment()["packages"], "numpy": "1.0.0"}}
    monkeypatch.setattr("assure.gate.integrity.environment", lambda: other)
    result = _gate(evidence)
    assert not result.passed
    assert any(s.startswith("environment:") and "numpy" in s for s in result.stale)


def test_the_environment_is_recorded_and_keys_every_stored_unit(evidence):
    from assure.environment import environment

    data = json.loads((evidence / "results.json").read_text())
    assert data["environment"] == json.loads(json.dumps(environment()))
    specs = [json.loads(s) for (s,) in sqlite3.connect(evidence / "campaign.sqlite").execute(
        "SELECT spec FROM units")]
    assert specs and all(s["environment"] for s in specs)


def _keys(tmp_path: Path) -> tuple[Path, Path]:
    from cryptography.hazmat.primitives import serialization
    from cryptography.hazmat.primitives.asymmetric.ed25519 import Ed25519PrivateKey

    key = Ed25519PrivateKey.generate()
    private, public = tmp_path / "runner.pem", tmp_path / "runner.pub.pem"
    private.write_bytes(key.private_bytes(serialization.Encoding.PEM,
                                          serialization.PrivateFormat.PKCS8,
                                          serialization.NoEncryption()))
    public.write_bytes(key.public_key().public_bytes(
        serialization.Encoding.PEM, serialization.PublicFormat.SubjectPublicKeyInfo))
    return private, public


def test_signed_evidence_verifies_and_may_skip_re_execution(evidence, tmp_path, run_cli):
    private, public = _keys(tmp_path)
    signed = run_cli("sign-evidence", str(evidence), "--key-file", str(private),
                     "--root", str(evidence.parent))
    assert signed.code == 0, signed.err
    ok = run_cli("gate", "--evidence", str(evidence), "--root", str(evidence.parent),
                 "--trusted-key", str(public), "--recheck", "0",
                 "--policy", str(evidence.parent / "policy.yaml"))
    assert ok.code == 0 and "signed by the trusted runner" in ok.out, ok.out + ok.err


def test_with_a_trusted_key_unsigned_and_mis_signed_evidence_is_refused(evidence, tmp_path):
    from assure.gate.sign import sign_evidence

    private, public = _keys(tmp_path)
    unsigned = _gate(evidence, trusted_key=str(public))
    assert not unsigned.passed and any("missing" in f for f in unsigned.forged)
    (tmp_path / "other").mkdir()
    other, _ = _keys(tmp_path / "other")
    sign_evidence(evidence, evidence.parent, str(other))  # the author's own key
    wrong = _gate(evidence, trusted_key=str(public))
    assert any("does not verify" in f and "another key" in f for f in wrong.forged)
    sign_evidence(evidence, evidence.parent, str(private))
    assert _gate(evidence, trusted_key=str(public)).passed
    data = json.loads((evidence / "evidence.json").read_text())
    (evidence / "evidence.json").write_text(json.dumps(data, indent=1))  # same content
    edited = _gate(evidence, trusted_key=str(public))
    assert any("evidence_sha256 differs" in f for f in edited.forged), edited.forged


def test_recheck_0_without_a_trusted_signature_is_refused(evidence, run_cli):
    bad = run_cli("gate", "--evidence", str(evidence), "--root", str(evidence.parent),
                  "--recheck", "0", "--policy", str(evidence.parent / "policy.yaml"))
    assert bad.code == 2 and "--recheck 0" in bad.err and len(bad.err.splitlines()) == 1


def test_stale_evidence_is_not_signed(evidence, tmp_path, run_cli):
    private, _ = _keys(tmp_path)
    (evidence.parent / "edge.json").write_text((evidence.parent / "edge.json").read_text()
                                               + " ")
    bad = run_cli("sign-evidence", str(evidence), "--key-file", str(private),
                  "--root", str(evidence.parent))
    assert bad.code == 1 and "refusing to sign" in bad.err
    assert not (evidence / "evidence.sig.json").exists()


def test_the_gate_reads_no_input_outside_the_root_and_the_evidence(evidence, tmp_path):
    secret = tmp_path / "secret.txt"
    secret.write_text("not the gate's to read")
    data = json.loads((evidence / "results.json").read_text())
    data["inputs"] = {"../secret.txt": "0" * 64, str(secret): "0" * 64,
                      "/proc/self/mem": "0" * 64, "suite:../../x": "0" * 64}
    for name in list(data["inputs"]):
        one = {**data, "inputs": {name: "0" * 64}}
        _rejudge(evidence, one)
        result = _gate(evidence)
        assert not result.passed and len(result.stale) == 1, result.stale
        assert "outside" in result.stale[0] or "not a plain name" in result.stale[0]
        assert "0" * 12 not in result.stale[0].split("recorded")[-1]


def test_hashing_stops_at_the_first_changed_input(evidence):
    for name in ("edge.json", "campaign.yaml"):  # (the release policy pins requirements.yaml)
        path = evidence.parent / name
        path.write_text(path.read_text() + "\n")
    stale = [s for s in _gate(evidence).stale if s.startswith("input")]
    assert len(stale) == 1


def test_hashing_is_bounded_and_refuses_special_files(tmp_path):
    import os

    import pytest

    from assure.errors import InputError
    from assure.limits import MAX_HASHED_BYTES

    sparse = tmp_path / "sparse.bin"
    with open(sparse, "wb") as handle:
        handle.truncate(MAX_HASHED_BYTES + 1)
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    for path, why in ((sparse, "limit"), (fifo, "not a regular file"),
                      (Path("/proc/self/mem"), "cannot read")):
        with pytest.raises(InputError, match=why):
            sha256_file(path)
