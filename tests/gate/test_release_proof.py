"""The baseline is a release, and a release copies what the gate verified (issue 24)."""

import json
import shutil
from pathlib import Path

import pytest

import assure.gate.release as release_module
from assure.errors import CheckFailed, InputError
from assure.gate import run_gate
from assure.gate.ledger import LEDGER_NAME
from assure.gate.release import release


def _copy(released: Path, tmp_path: Path) -> Path:
    copy = tmp_path / "releases" / released.name
    shutil.copytree(released, copy)
    return copy


def test_a_release_holds_its_evidence_and_requires_a_baseline_after_the_first(
        project, released, tmp_path, again):
    record = json.loads((released / "release.json").read_text())
    assert set(record["evidence_files"]) == {"evidence.json", "results.json",
                                             "requirements.yaml"}
    assert record["baseline_release"] is None and record["recheck"]["units"] >= 1
    assert not any(p.name.startswith(".") for p in released.parent.iterdir())
    with pytest.raises(InputError, match="--baseline: .* holds 1 release"):
        release("policies/tiny", again, released.parent, root=again.parent)
    with pytest.raises(InputError, match="--first-release: .* already holds"):
        release("policies/tiny", again, released.parent, root=again.parent,
                first_release=True)


def test_a_first_release_must_say_so(evidence):
    with pytest.raises(InputError, match="a first release says so with --first-release"):
        release("policies/tiny", evidence, evidence.parent / "releases", root=evidence.parent)


def test_a_tampered_baseline_is_refused(project, released, tmp_path, again):
    base = _copy(released, tmp_path)
    results = base / "evidence" / "results.json"
    data = json.loads(results.read_text())
    data["runs"][0]["outcomes"][0] = "collision"
    results.write_text(json.dumps(data))
    result = run_gate(again, baseline_dir=base, root=again.parent)
    assert not result.passed and result.baseline is None
    assert any("results.json differs from the sha256 in release.json" in f
               for f in result.forged), result.forged


def test_a_baseline_record_naming_another_candidate_is_refused(project, released, tmp_path, again):
    base = _copy(released, tmp_path)
    record = json.loads((base / "release.json").read_text())
    # The same policy without its runtime assurance: weaker, and never released.
    record["candidate"] = {**record["candidate"], "name": "policies/tiny@mask",
                           "shield": "mask"}
    (base / "release.json").write_text(json.dumps(record))
    result = run_gate(again, baseline_dir=base, root=again.parent)
    assert not result.passed
    assert any("policies/tiny@mask," in f and "tampered" in f for f in result.forged), \
        result.forged


def test_the_candidates_own_evidence_is_refused_as_its_baseline(project, released):
    with pytest.raises(InputError, match="the candidate's own evidence"):
        run_gate(project / "out", baseline_dir=released, root=project)


def test_a_policy_swapped_between_gate_and_copy_is_not_released(evidence, monkeypatch):
    real = release_module.run_gate
    weights = evidence.parent / "policies" / "tiny" / "training_log.csv"

    def gate_then_swap(*args, **kw):
        result = real(*args, **kw)
        weights.write_text(weights.read_text() + "\n")  # the TOCTOU window
        return result

    monkeypatch.setattr(release_module, "run_gate", gate_then_swap)
    out = evidence.parent / "releases"
    with pytest.raises(CheckFailed, match="changed after the gate: nothing released"):
        release("policies/tiny", evidence, out, root=evidence.parent, first_release=True,
                policy_file=evidence.parent / "policy.yaml")
    # Only the ledger's record of the attempt (assure.gate.ledger) may be there: no release.
    assert not out.exists() or {p.name for p in out.iterdir()} <= {LEDGER_NAME}


@pytest.mark.parametrize("kind", ["hidden", "symlink"])
def test_hidden_files_and_symlinks_in_the_policy_folder_are_refused(evidence, kind):
    policy = evidence.parent / "policies" / "tiny"
    if kind == "hidden":
        (policy / ".cache").write_text("x")
    else:
        (policy / "extra").symlink_to("/etc/hostname")
    with pytest.raises(InputError, match="hidden file" if kind == "hidden" else "symlink"):
        release("policies/tiny", evidence, evidence.parent / "releases",
                root=evidence.parent, first_release=True,
                policy_file=evidence.parent / "policy.yaml")


def test_release_cli_requires_a_baseline_choice(evidence, run_cli):
    bad = run_cli("release", "policies/tiny", "--evidence", str(evidence), "--root",
                  str(evidence.parent), "--out", str(evidence.parent / "releases"))
    assert bad.code == 2 and "--first-release" in bad.err
    ok = run_cli("release", "policies/tiny", "--evidence", str(evidence), "--root",
                 str(evidence.parent), "--out", str(evidence.parent / "releases"),
                 "--first-release", "--policy", str(evidence.parent / "policy.yaml"))
    assert ok.code == 0, ok.err


def test_a_second_release_names_its_baseline(project, released, tmp_path, again):
    out = tmp_path / "releases"
    shutil.copytree(released, out / "tiny-v1")  # the same policy, so another name
    target = release("policies/tiny", again, out, root=again.parent,
                     baseline_dir=out / "tiny-v1")
    record = json.loads((target / "release.json").read_text())
    assert record["baseline_release"]["name"] == "tiny-v1" and record["baseline"]
