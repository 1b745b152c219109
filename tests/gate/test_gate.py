import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from assure.fileio import atomic_write_json, sha256_file
from assure.gate import run_gate
from assure.gate.compare import regressions
from assure.gate.junit import junit_xml
from assure.safety.evidence import EvidenceItem, EvidenceSet, RequirementVerdict, write_evidence


def _item(req: str, verdict: str, inputs: dict[str, str]) -> EvidenceItem:
    return EvidenceItem(id=f"{req}.1", requirement=req, criterion=f"{req}.1", kind="proportion",
                        verdict=verdict, sentence=f"{req} is {verdict}", inputs=inputs)


def _evidence_dir(tmp_path: Path, verdicts: dict[str, tuple[str, bool]], runs=None,
                  name: str = "ev") -> Path:
    """An evidence folder whose one input is a real file under tmp_path."""
    data = tmp_path / "input.txt"
    if not data.exists():
        data.write_text("layouts v1")
    inputs = {"input.txt": sha256_file(data)}
    reqs = tuple(RequirementVerdict(rid, v, req, f"{rid} statement", (_item(rid, v, inputs),))
                 for rid, (v, req) in verdicts.items())
    folder = tmp_path / name
    write_evidence(folder / "evidence.json",
                   EvidenceSet(reqs, inputs, "test", "2026-01-01T00:00:00+00:00"))
    atomic_write_json(folder / "results.json", {"runs": runs or []})
    return folder


def _run(nav: str, successes: int, episodes: int = 2000) -> dict:
    return {"navigator": nav, "suite": "paper-32-128", "shield": "off", "fault": "none",
            "successes": successes, "episodes": episodes}


def test_good_evidence_passes(tmp_path):
    ev = _evidence_dir(tmp_path, {"REQ-1": ("holds", True), "REQ-2": ("fails", False)})
    result = run_gate(ev, root=tmp_path)
    assert result.passed and result.exit_code == 0


@pytest.mark.parametrize(("verdict", "field"), [("fails", "failed"), ("no-evidence", "missing")])
def test_a_required_requirement_that_does_not_hold_fails(tmp_path, verdict, field):
    ev = _evidence_dir(tmp_path, {"REQ-1": ("holds", True), "REQ-2": (verdict, True)})
    result = run_gate(ev, root=tmp_path)
    assert not result.passed and result.exit_code == 1
    assert getattr(result, field) == ["REQ-2"]


def test_stale_evidence_fails(tmp_path):
    ev = _evidence_dir(tmp_path, {"REQ-1": ("holds", True)})
    (tmp_path / "input.txt").write_text("layouts v2")
    result = run_gate(ev, root=tmp_path)
    assert not result.passed and result.stale and "input.txt" in result.stale[0]


def test_a_worse_candidate_fails_but_noise_does_not(tmp_path):
    good = {"REQ-1": ("holds", True)}
    base = _evidence_dir(tmp_path, good, [_run("p", 1960)], name="base")
    worse = _evidence_dir(tmp_path, good, [_run("p", 1880)], name="worse")
    noisy = _evidence_dir(tmp_path, good, [_run("p", 1952)], name="noisy")
    result = run_gate(worse, base, root=tmp_path)
    assert not result.passed and result.compared == 1 and "1880/2000" in result.regressions[0]
    assert run_gate(noisy, base, root=tmp_path).passed


def test_regression_test_needs_the_margin_and_significance():
    base = [_run("p", 900, 1000)]
    assert regressions([_run("p", 885, 1000)], base, margin=0.01)[0] == []
    assert len(regressions([_run("p", 850, 1000)], base, margin=0.01)[0]) == 1
    assert regressions([_run("q", 0, 1000)], base)[1] == 0  # nothing to compare


def test_junit_keeps_failures_and_errors_apart(tmp_path):
    ev = _evidence_dir(tmp_path, {"A": ("holds", True), "B": ("fails", True),
                                  "C": ("no-evidence", False)})
    from assure.safety.evidence import load_evidence

    root = ET.fromstring(junit_xml(load_evidence(ev)))
    suite = root.find("testsuite")
    assert (suite.get("tests"), suite.get("failures"), suite.get("errors")) == ("3", "1", "1")
    cases = {c.get("name"): c for c in suite.iter("testcase")}
    assert cases["B"].find("failure") is not None and cases["C"].find("error") is not None
    assert cases["A"].find("failure") is None and cases["A"].find("error") is None


def test_gate_cli_exit_codes_and_junit(run_cli, tmp_path):
    ev = _evidence_dir(tmp_path, {"REQ-1": ("holds", True), "REQ-2": ("fails", True)})
    junit = tmp_path / "junit.xml"
    res = run_cli("gate", "--evidence", str(ev), "--root", str(tmp_path), "--junit", str(junit))
    assert res.code == 1 and "gate: FAIL" in res.out
    assert ET.parse(junit).getroot().find("testsuite").get("failures") == "1"
    missing = run_cli("gate", "--evidence", str(tmp_path / "nowhere"))
    assert missing.code == 2 and "run the campaign first" in missing.err


def test_gate_refuses_malformed_evidence(run_cli, tmp_path):
    folder = tmp_path / "bad"
    folder.mkdir()
    (folder / "evidence.json").write_text(json.dumps({"format": "other"}))
    res = run_cli("gate", "--evidence", str(folder))
    assert res.code == 2 and "format" in res.err
