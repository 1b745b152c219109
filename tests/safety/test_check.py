"""Acceptance criteria over hand-made campaign results: holds, fails, no-evidence.

The results carry the candidate being judged, as the gate passes them: criteria that select
``shield: [deployed]`` read only the runs behind that candidate's shield.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from assure.safety import (
    check_requirements,
    default_requirements_path,
    load_evidence,
    load_requirements,
    write_evidence,
)
from assure.safety.evidence import CampaignEvidence
from assure.safety.requirements import RequirementSet

CONFIGS = [(32, 32), (32, 64), (32, 128), (32, 256), (64, 64), (64, 128), (64, 256), (64, 512)]


def run(size: int = 32, k: int = 32, shield: str = "mask", episodes: int = 2000, **extra) -> dict:
    """A results-contract RUN with the counts a criterion reads."""
    base = {"kind": "paper", "navigator": "policies/ppo-lstm-8", "suite": f"paper-{size}-{k}",
            "size": size,
            "n_obstacles": k, "shield": shield, "fault": "none", "deterministic": False,
            "episodes": episodes, "successes": episodes, "collisions": 0, "timeouts": 0,
            "halted": 0, "solvable": episodes, "halted_unsolvable": 0,
            "conditions": deployed_conditions(shield)}
    out = base | extra
    if not out["suite"].startswith("paper-") and "kind" not in extra:  # a suite run
        out |= {"kind": "suite", "size": None, "n_obstacles": None}
    return out


def deployed_conditions(shield: str, **over) -> dict:
    """The conditions the shipped requirements pin (1000 steps, sampled moves)."""
    return {"max_steps": 1000, "moves": "sampled", "streams": "episode-v1", "fault": "none",
            "shield": shield, "risk": ""} | over


def judged(*runs: dict, shield: str = "mask", **sections) -> dict:
    """Results of one candidate, ``policies/ppo-lstm-8`` behind ``shield``."""
    return {"runs": list(runs), **sections,
            "candidate": {"policy": "policies/ppo-lstm-8", "shield": shield}}


def paper(shield: str = "mask", **extra) -> list[dict]:
    """A run of each of the eight paper configurations."""
    return [run(s, k, shield=shield, **extra) for s, k in CONFIGS]


@pytest.fixture(scope="module")
def reqs() -> RequirementSet:
    return load_requirements(default_requirements_path())


def item(evidence, item_id: str):
    return next(i for i in evidence.items() if i.id == item_id)


def test_zero_collisions_in_16000_episodes_holds(reqs) -> None:
    ev = check_requirements(reqs, judged(*paper()))
    it = item(ev, "REQ-001.1/policies/ppo-lstm-8/mask")
    assert it.verdict == "holds"
    assert it.sentence == ("0 collisions in 16,000 episodes: collision probability under "
                           "1.9e-4 at 95%")
    assert it.bound == pytest.approx(1 - 0.05 ** (1 / 16_000))
    assert it.details["events"] == 0 and it.details["trials"] == 16_000


def test_one_collision_fails(reqs) -> None:
    runs = paper()
    runs[3] = run(32, 256, collisions=1, successes=1999)
    ev = check_requirements(reqs, judged(*runs))
    assert item(ev, "REQ-001.1/policies/ppo-lstm-8/mask").verdict == "fails"
    assert ev.get("REQ-001").verdict == "fails" and ev.verdict == "fails"


def test_too_few_episodes_or_configurations_is_no_evidence(reqs) -> None:
    short = check_requirements(reqs, judged(*paper(episodes=100)))
    it = item(short, "REQ-001.1/policies/ppo-lstm-8/mask")
    assert it.verdict == "no-evidence" and "2,000 needed" in it.sentence
    few = check_requirements(reqs, judged(run(32, 32)))
    sentence = item(few, "REQ-001.1/policies/ppo-lstm-8/mask").sentence
    assert sentence.startswith("no run of required suite(s) paper-32-64, paper-32-128")


def test_only_the_deployed_shield_is_judged(reqs) -> None:
    runs = paper() + paper(shield="mask+rta")
    runs[-1] = run(64, 512, shield="mask+rta", collisions=2, successes=1998)
    masked = check_requirements(reqs, judged(*runs, shield="mask"))
    assert [i.id for i in masked.get("REQ-001").items if i.criterion == "REQ-001.1"] == [
        "REQ-001.1/policies/ppo-lstm-8/mask"]
    assert item(masked, "REQ-001.1/policies/ppo-lstm-8/mask").verdict == "holds"
    rta = check_requirements(reqs, judged(*runs, shield="mask+rta"))
    assert item(rta, "REQ-001.1/policies/ppo-lstm-8/mask+rta").verdict == "fails"


def test_success_rate_and_halting_on_unsolvable(reqs) -> None:
    good = run(32, 256, shield="mask+rta", episodes=2000, successes=1900, solvable=1900,
               halted=100, halted_unsolvable=100)
    bad = run(32, 128, shield="mask+rta", episodes=2000, successes=1800, solvable=1900,
              halted=50, halted_unsolvable=50, timeouts=150)
    ev = check_requirements(reqs, judged(good, bad, shield="mask+rta"))
    assert item(ev, "REQ-003.1/policies/ppo-lstm-8/paper-32-256").verdict == "holds"
    failed = item(ev, "REQ-003.1/policies/ppo-lstm-8/paper-32-128")
    assert failed.verdict == "fails" and failed.measured == pytest.approx(1800 / 1900)
    halting = item(ev, "REQ-004.1/policies/ppo-lstm-8")
    assert halting.verdict == "fails" and halting.details["trials"] == 200
    assert halting.details["events"] == 50  # the bad run's unsolvable episodes without a halt
    assert item(ev, "REQ-004.2/policies/ppo-lstm-8").verdict == "fails"


def test_missing_metrics_and_sections_are_no_evidence(reqs) -> None:
    runs = paper()
    del runs[0]["collisions"]
    ev = check_requirements(reqs, judged(*runs))
    it = item(ev, "REQ-001.1/policies/ppo-lstm-8/mask")
    assert it.verdict == "no-evidence" and "'collisions'" in it.sentence
    assert ev.get("REQ-006").verdict == "no-evidence"
    assert ev.get("REQ-011").verdict == "no-evidence" and not ev.get("REQ-011").items


def test_value_criteria(reqs) -> None:
    results = {"runs": [], "coverage": {"percent": 97.5},
               "distinctness": {"a/training_set.json": {"passed": True},
                                "b/training_set.json": {"passed": False}},
               "falsification": {"runs": [{"complete": True}, {"complete": True}],
                                 "counterexamples": [{}, {}]}}
    ev = check_requirements(reqs, results)
    assert ev.get("REQ-006").verdict == "holds"
    assert "97.5 (needs >= 95)" in ev.get("REQ-006").items[0].sentence
    verdicts = {i.id: i.verdict for i in ev.get("REQ-005").items}
    assert verdicts == {"REQ-005.1/a/training_set.json": "holds",
                        "REQ-005.1/b/training_set.json": "fails"}
    assert ev.get("REQ-010").items[0].measured == 2 and ev.get("REQ-010").verdict == "holds"
    low = check_requirements(reqs, {"coverage": {"percent": 50.0}})
    assert low.get("REQ-006").verdict == "fails"


def test_fault_runs_are_read_from_the_faults_list(reqs) -> None:
    faulty = run(32, 128, fault="sensor-miss=0.05", episodes=500, collisions=10, successes=480,
                 solvable=495, suite="fault-32-128", kind="fault")
    ev = check_requirements(reqs, judged(faults=[faulty]))
    it = item(ev, "REQ-007.2/policies/ppo-lstm-8/mask/sensor-miss=0.05")
    assert it.verdict == "holds" and it.details["events"] == 10
    assert ev.get("REQ-008").verdict == "no-evidence"


def _fault(k: int, fault: str, collisions: int, suite: str | None = None) -> dict:
    return run(32, k, fault=fault, episodes=1000, collisions=collisions,
               successes=1000 - collisions, suite=suite or f"fault-32-{k}", kind="fault")


@pytest.mark.parametrize("fault", ["sensor-miss=0.01", "wind=0.05", "anomaly-stuck=0.3",
                                   "gps-noise=1"])
def test_fault_requirements_judge_only_the_32_128_runs(reqs, fault: str) -> None:
    # The limits are stated for 32/128: a denser grid's (or a suite's) worse rate must not
    # pool into them, and a bad 32/128 run must fail however good the others are.
    req = {"sensor-miss": "REQ-007", "wind": "REQ-008", "anomaly-stuck": "REQ-016",
           "gps-noise": "REQ-009"}[fault.split("=")[0]]
    others = [_fault(256, fault, 900), _fault(128, fault, 900, suite="fault-edge-cases")]
    good = check_requirements(reqs, judged(faults=[_fault(128, fault, 0), *others]))
    judged_items = [i for i in good.get(req).items if i.verdict != "no-evidence"]
    assert judged_items and all(i.verdict == "holds" for i in judged_items)
    assert all(i.details["trials"] == 1000 for i in judged_items)  # one run, not pooled
    bad = check_requirements(reqs, judged(faults=[_fault(128, fault, 900), _fault(256, fault, 0)]))
    assert bad.get(req).verdict == "fails"


def test_item_inputs_leave_out_other_navigators(reqs) -> None:
    inputs = {"policies/ppo-lstm-8/model.safetensors": "a" * 64,
              "policies/ppo/model.safetensors": "b" * 64, "scenarios/campaign.yaml": "c" * 64}
    other = run(navigator="policies/ppo")
    ev = check_requirements(reqs, judged(run(), other, inputs=inputs))
    names = set(item(ev, "REQ-001.1/policies/ppo-lstm-8/mask").inputs)
    assert "policies/ppo-lstm-8/model.safetensors" in names
    assert "scenarios/campaign.yaml" in names
    assert "policies/ppo/model.safetensors" not in names


def test_evidence_round_trip_and_determinism(reqs, tmp_path: Path) -> None:
    results = judged(*paper(), code_version="0.1+test", inputs={"x": "d" * 64})
    a = check_requirements(reqs, results, created="2026-01-01T00:00:00+00:00")
    b = check_requirements(reqs, results, created="2026-01-01T00:00:00+00:00")
    assert a.to_dict() == b.to_dict()
    path = write_evidence(tmp_path / "evidence.json", CampaignEvidence((a,), "r" * 64, "c" * 64))
    back = load_evidence(tmp_path)
    assert back.primary.to_dict() == a.to_dict()
    assert load_evidence(path).primary.verdict == a.verdict
    assert back.results_sha256 == "r" * 64 and back.code_fingerprint == "c" * 64
    doc = a.to_dict()
    assert doc["requirements"]["REQ-001"]["required"] is True
    assert doc["inputs"]["x"] == "d" * 64 and doc["code_version"] == "0.1+test"


def test_bad_evidence_file_is_an_input_error(tmp_path: Path) -> None:
    from assure.errors import InputError

    (tmp_path / "evidence.json").write_text('{"format": "other"}', encoding="utf-8")
    with pytest.raises(InputError, match="format"):
        load_evidence(tmp_path)
    (tmp_path / "evidence.json").write_text("{", encoding="utf-8")
    with pytest.raises(InputError, match="not valid JSON"):
        load_evidence(tmp_path)


def test_other_suites_criterion_leaves_paper_suites_out(reqs) -> None:
    edge = run(suite="edge-cases", episodes=300)
    ev = check_requirements(reqs, judged(run(32, 32), edge))
    ids = [i.id for i in ev.get("REQ-001").items if i.criterion == "REQ-001.2"]
    assert ids == ["REQ-001.2/policies/ppo-lstm-8/mask/edge-cases"]


def test_distinct_thresholds_come_from_the_data(reqs, tmp_path: Path) -> None:
    from assure.errors import InputError
    from assure.safety import distinct_thresholds

    thresholds = distinct_thresholds(reqs)
    assert thresholds.max_exact_fraction == reqs.thresholds["distinct"]["max_exact_fraction"]
    bad = reqs.model_copy(update={"thresholds": {"distinct": {"max_exact": 0}}})
    with pytest.raises(InputError, match="thresholds.distinct.max_exact"):
        distinct_thresholds(bad)
    wide = reqs.model_copy(update={"thresholds": {"distinct": {"near_radius": 4}}})
    with pytest.raises(InputError, match=f"^{reqs.source}: .*'near_radius' is 4; give 0 to 3"):
        distinct_thresholds(wide)  # beyond what the near-duplicate index is built for


def test_a_run_without_a_count_or_with_a_fraction_for_one_is_no_evidence(reqs) -> None:
    for bad in ({k: v for k, v in run().items() if k != "collisions"}, run(collisions=1.5)):
        runs = [bad, *paper()[1:]]
        it = item(check_requirements(reqs, judged(*runs)), "REQ-001.1/policies/ppo-lstm-8/mask")
        assert it.verdict == "no-evidence" and "has no count 'collisions'" in it.sentence


@pytest.mark.parametrize("over", [{"max_steps": 20000}, {"moves": "deterministic"}, None])
def test_runs_under_other_conditions_than_the_deployed_ones_are_no_evidence(reqs, over):
    conditions = None if over is None else deployed_conditions("mask", **over)
    ev = check_requirements(reqs, judged(*paper(conditions=conditions)))
    (found,) = [i for i in ev.items() if i.criterion == "REQ-001.1"]
    assert found.verdict == "no-evidence" and "max_steps 1000, moves sampled" in found.sentence
