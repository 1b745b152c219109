"""The release ledger counts attempts; the m-th attempt of a line is judged at levels / m."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from assure.errors import IntegrityError
from assure.gate.baseline import compare_with_baseline
from assure.gate.decision import run_gate
from assure.gate.ledger import LEDGER_NAME, Attempt, attempt_number, read_entries, record
from assure.results.campaign_results import CampaignResults
from assure.results.candidate import Candidate
from assure.results.conditions import RunConditions
from assure.results.records import Counts, RunKind, RunRecord


def _confidences(result) -> set[float]:
    return {item.details["confidence"] for req in result.case.requirements
            for item in req.items if "confidence" in (item.details or {})}


def test_the_second_attempt_is_judged_at_half_the_level(evidence, tmp_path):
    ledger = tmp_path / "releases"
    policy = evidence.parent / "policy.yaml"  # the test project's release policy
    first = run_gate(evidence, ledger=ledger, root=evidence.parent, policy=policy)
    assert first.attempt == 1 and _confidences(first) == {0.95}
    # The same evidence again: not a new attempt.
    again = run_gate(evidence, ledger=ledger, root=evidence.parent, policy=policy)
    assert again.attempt == 1
    other = tmp_path / "other"  # a re-roll: other results for the same candidate
    shutil.copytree(evidence, other)
    data = json.loads((other / "evidence.json").read_text())
    data["results_sha256"] = "0" * 64
    (other / "evidence.json").write_text(json.dumps(data))
    second = run_gate(other, ledger=ledger, root=evidence.parent, policy=policy)
    assert second.attempt == 2 and _confidences(second) == {0.975}
    entries = read_entries(ledger)
    assert [e["attempt"] for e in entries] == [1, 1, 2] and entries[2]["level"] == 0.025


def _run(wins: int, n: int = 400) -> RunRecord:
    outcomes = ("success",) * wins + ("timeout",) * (n - wins)
    cond = RunConditions(1000, "sampled", "episode-v1", "none", "mask+rta", "")
    return RunRecord(RunKind.PAPER, "policies/p", "mask+rta", "none", "paper-32-128", 32, 128,
                     False, Counts(n, wins, 0, n - wins, 0, n, 0), (10,) * n, outcomes,
                     layout_source="same", conditions=cond)


def _results(run: RunRecord) -> CampaignResults:
    rules = {"alpha": 0.05, "runs": [{"suite": "paper-*", "margin": 0.05, "min_episodes": 50}]}
    return CampaignResults(campaign="c", quick=False, runs=(run,), faults=(), notes=(),
                           coverage=None, distinctness=None, falsification=None, training=[],
                           inputs={}, code_version="0", comparisons=rules)


def test_a_comparison_that_passes_once_fails_as_the_second_attempt():
    cand = Candidate.parse("policies/p@mask+rta")
    base, mine = _results(_run(400)), _results(_run(390))
    once = compare_with_baseline(mine, cand, base, cand)
    twice = compare_with_baseline(mine, cand, base, cand, alpha_divisor=2)
    (a,), (b,) = once.comparisons, twice.comparisons
    assert a.passes and a.alpha == 0.05
    assert b.alpha == 0.025 and b.lower < a.lower


def test_a_signed_ledger_refuses_a_removed_entry(tmp_path, monkeypatch):
    monkeypatch.setenv("ASSURE_SIGNING_KEY", "k" * 40)
    for i in range(3):
        record(tmp_path, Attempt("first", "p@mask", f"r{i}", f"e{i}"), passed=False, level=0.05)
    assert attempt_number(tmp_path, Attempt("first", "p@mask", "r9", "e9")) == 4
    path = Path(tmp_path) / LEDGER_NAME
    lines = path.read_text().splitlines()
    path.write_text("\n".join([lines[0], lines[2]]) + "\n")  # forget the second attempt
    with pytest.raises(IntegrityError, match="ledger.jsonl:2: the entry's signature"):
        read_entries(tmp_path)


def test_a_rare_event_criterion_is_tightened_on_the_second_attempt():
    from assure.gate.ledger import corrected
    from assure.safety import load_requirements
    from assure.safety.requirements import Rare, default_requirements_path

    reqs = load_requirements(default_requirements_path())
    rare = [c for r in corrected(reqs, 2).requirements for c in r.criteria
            if isinstance(c, Rare)]
    assert rare and all(abs(c.confidence - 0.975) < 1e-12 for c in rare)
