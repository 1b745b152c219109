"""Sequential claims in the campaign: a listed fault run stops once its claim is decided."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import yaml

from assure.campaign.config import load_campaign
from assure.campaign.run import run_campaign
from assure.errors import InputError
from assure.safety.early_stop import Claim, audit, first_stop
from assure.safety.stats import upper_bound

PLANNED, EVERY = 120, 20


def _requirements(limits: dict[str, float]) -> dict:
    """One claim per wind level on the random walker's fault runs behind the mask."""
    reqs = []
    for i, (fault, limit) in enumerate(limits.items(), start=1):
        reqs.append({"id": f"REQ-S{i}", "statement": "s", "rationale": "r",
                     "ffa_rows": ["FFA-MV-2"], "verification": ["test"], "required": False,
                     "criteria": [{"id": f"REQ-S{i}.1", "kind": "proportion",
                                   "description": "d",
                                   "select": {"source": "faults", "suite": ["fault-8-6"],
                                              "shield": ["mask"], "fault": [fault]},
                                   "events": "collisions", "trials": "episodes",
                                   "group_by": ["navigator", "shield", "fault"],
                                   "min_trials": PLANNED, "max_upper": limit}]})
    return {"version": 1, "requirements": reqs}


LIMITS = {"wind=0.1": 0.95, "wind=0.2": 0.78, "wind=0.3": 0.3}
"""Decided met early, about its own rate (undecided), decided failed early."""


def _campaign(tmp_path: Path, workers: int = 1, early: dict | None = None,
              limits: dict[str, float] | None = None, name: str = "c",
              chunk: int = 500) -> Path:
    (tmp_path / "requirements.yaml").write_text(yaml.safe_dump(_requirements(
        limits or LIMITS)))
    cfg = {"name": "early", "root": ".", "seed": 2, "max_steps": 60, "chunk": chunk,
           "workers": workers, "navigators": [{"name": "random"}],
           "paper": {"episodes": 20, "configurations": [[8, 6]]},
           "faults": {"navigators": ["random"], "shields": ["off", "mask"],
                      "settings": list(limits or LIMITS),
                      "configurations": [{"size": 8, "obstacles": 6}], "episodes": PLANNED},
           "requirements": "requirements.yaml", "controls": None, "output": "out"}
    if early is not None:
        cfg["early_stop"] = early
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


EARLY = {"every": EVERY, "runs": [{"suite": ["fault-*"], "shield": ["mask"]}]}


def _run(tmp_path: Path, out: str, **kw) -> dict:
    run_campaign(_campaign(tmp_path, **kw), out=tmp_path / out)
    return json.loads((tmp_path / out / "results.json").read_text())


def _fault(results: dict, fault: str, shield: str = "mask") -> dict:
    return next(r for r in results["faults"] if r["fault"] == fault and r["shield"] == shield)


def _items(tmp_path: Path, out: str) -> dict:
    evidence = json.loads((tmp_path / out / "evidence.json").read_text())
    return {i["id"]: i for req in evidence["cases"][0]["requirements"].values()
            for i in req["items"]}


@pytest.fixture(scope="module")
def stopped(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    root = tmp_path_factory.mktemp("early")
    return root, _run(root, "out", early=EARLY)


def test_a_decided_run_stops_at_a_look_and_says_so(stopped):
    root, results = stopped
    met = _fault(results, "wind=0.1")
    record = met["early_stop"]
    assert record["stopped"] is True and record["planned"] == PLANNED
    assert record["episodes"] == met["episodes"] == len(met["outcomes"]) < PLANNED
    assert record["episodes"] % EVERY == 0
    (claim,) = record["claims"]
    assert claim["criterion"] == "REQ-S1.1" and claim["decision"] == "met"
    assert claim["bound"] < 0.95 and claim["confidence"] == 0.95
    assert audit(met) == (audit(met)[0], "")
    failed = _fault(results, "wind=0.3")["early_stop"]
    assert failed["stopped"] and failed["claims"][0]["decision"] == "failed"
    assert any("monitored run(s) stopped once decided" in n for n in results["notes"])
    import jsonschema

    schema = Path(__file__).parents[2] / "docs" / "results.schema.json"
    jsonschema.validate(results, json.loads(schema.read_text()))


def test_a_run_whose_claim_is_not_decided_flies_its_full_episodes(stopped):
    """The mutation test: with the decision disabled (a limit the sequence cannot decide
    before the end), the same run flies all its planned episodes."""
    _, results = stopped
    undecided = _fault(results, "wind=0.2")
    assert undecided["episodes"] == PLANNED
    assert undecided["early_stop"]["stopped"] is False
    assert undecided["early_stop"]["claims"][0]["decision"] is None


def test_only_monitored_runs_are_cut_at_their_looks(tmp_path):
    from assure.campaign.plan import plan_units

    cfg = load_campaign(_campaign(tmp_path, early=EARLY))
    units, _ = plan_units(cfg, tmp_path, [], False)
    sizes = {}
    for u in units:
        sizes.setdefault((u.shield, u.fault), []).append(u.stop - u.start)
    assert sizes[("mask", "wind=0.1")] == [EVERY] * (PLANNED // EVERY)
    assert sizes[("mask", "none")] == sizes[("off", "wind=0.1")] == [PLANNED]


def test_unlisted_and_unread_runs_fly_in_full(stopped):
    _, results = stopped
    assert all(r["episodes"] == 20 and "early_stop" not in r for r in results["runs"])
    off = [r for r in results["faults"] if r["shield"] == "off"]
    assert off and all(r["episodes"] == PLANNED and "early_stop" not in r for r in off)


def test_a_stopped_run_is_judged_by_the_anytime_bound_not_the_fixed_n_one(stopped):
    root, results = stopped
    items = _items(root, "out")
    met, run = items["REQ-S1.1/random/mask/wind=0.1"], _fault(results, "wind=0.1")
    k, n = run["collisions"], run["episodes"]
    assert met["verdict"] == "holds"  # min_trials 120 gives way for a run stopped on it
    assert met["bound"] == pytest.approx(run["early_stop"]["claims"][0]["bound"])
    assert met["bound"] > upper_bound(k, n, 0.95)  # not Clopper-Pearson's
    assert "anytime-valid" in met["sentence"] and "stopped early" in met["sentence"]
    assert items["REQ-S3.1/random/mask/wind=0.3"]["verdict"] == "fails"
    flown = items["REQ-S2.1/random/mask/wind=0.2"]
    full = _fault(results, "wind=0.2")
    assert flown["bound"] > upper_bound(full["collisions"], PLANNED, 0.95)


@pytest.mark.slow  # about 20 s: a process pool per wave
def test_the_same_results_at_one_and_two_workers(stopped, tmp_path):
    _, one = stopped
    two = _run(tmp_path, "out2", early=EARLY, workers=2)
    key = lambda r: json.dumps(r, sort_keys=True)  # noqa: E731
    assert sorted(map(key, one["faults"])) == sorted(map(key, two["faults"]))


def test_units_finishing_out_of_order_change_no_decision(stopped, tmp_path, monkeypatch):
    """What two workers do to the order results come back in, without the pool: a backend
    that returns each wave reversed gives the same records."""
    from assure import backends

    def reversed_backend(fn, items, workers):
        for item in reversed(list(items)):
            yield item, fn(item)

    monkeypatch.setitem(backends.BACKENDS, "local", reversed_backend)
    _, one = stopped
    other = _run(tmp_path, "rev", early=EARLY, workers=2)
    key = lambda r: json.dumps(r, sort_keys=True)  # noqa: E731
    assert sorted(map(key, one["faults"])) == sorted(map(key, other["faults"]))


def test_a_resumed_campaign_reaches_the_same_stop(stopped, tmp_path):
    """A store holding units past the stop (a campaign first run without early stop) does
    not move it: the decision reads units in episode order and stops at the same look."""
    _, one = stopped
    full = _run(tmp_path, "out", chunk=EVERY)  # every unit of every run, cut as the looks
    assert all(r["episodes"] == PLANNED for r in full["faults"])
    outcome = run_campaign(_campaign(tmp_path, early=EARLY), out=tmp_path / "out")
    # Only the runs not monitored (the four behind off, the fault-free one behind the mask),
    # cut coarser now, fly again: a unit each.
    assert outcome.n_units_run == 5
    again = json.loads((tmp_path / "out" / "results.json").read_text())
    key = lambda r: json.dumps(r, sort_keys=True)  # noqa: E731
    assert sorted(map(key, again["faults"])) == sorted(map(key, one["faults"]))


def test_a_run_ending_before_its_first_look_is_a_fixed_n_run(tmp_path):
    """No look, no optional stop: judged by the fixed-n bound, no record (a --quick run's
    50-episode fault runs under the default's look every 100)."""
    results = _run(tmp_path, "late", early={"every": PLANNED, "runs": [{"suite": ["fault-*"]}]})
    assert all(r["episodes"] == PLANNED and "early_stop" not in r for r in results["faults"])
    assert any("ends before its first look" in n for n in results["notes"])


def test_without_the_section_every_run_flies_in_full(tmp_path):
    results = _run(tmp_path, "full")
    assert all(r["episodes"] == PLANNED and "early_stop" not in r for r in results["faults"])


def test_the_stop_is_the_first_look_its_outcomes_decide(stopped):
    _, results = stopped
    run = _fault(results, "wind=0.1")
    claims = [Claim("REQ-S1.1", "collisions", "episodes", 0.95, True, 0.95)]
    assert first_stop(claims, run["outcomes"], run["episode_optimal"], EVERY,
                      PLANNED) == run["episodes"]


def test_an_early_stop_pattern_on_paper_runs_is_refused(tmp_path):
    for suite in ("paper-*", "*", "*-8-6"):
        path = _campaign(tmp_path, early={"every": 10, "runs": [{"suite": [suite]}]})
        with pytest.raises(InputError, match="paper"):
            load_campaign(path)


def test_early_stop_refusals_are_one_line_and_exit_2(tmp_path):
    from assure.cli import main

    path = _campaign(tmp_path, early={"every": 10, "runs": [{"suite": ["paper-8-6"]}]})
    assert main(["run-campaign", "--config", str(path), "--out", str(tmp_path / "x")]) == 2
    for bad in ({"every": 0, "runs": [{"suite": ["fault-*"]}]}, {"runs": []},
                {"every": 10, "runs": [{"suite": ["fault-*"], "wat": 1}]}):
        with pytest.raises(InputError, match="early_stop"):
            load_campaign(_campaign(tmp_path, early=bad))


def test_the_report_shows_the_stop_and_the_anytime_interval(stopped):
    from assure.report.fault_view import fault_rows
    from assure.safety.stats import interval

    root, results = stopped
    rows = {(r[2], r[3]): r for r in fault_rows(results)}
    met = rows[("mask", "wind=0.1")]
    assert met[4] == f"{_fault(results, 'wind=0.1')['episodes']} of {PLANNED} (stopped early)"
    assert met[6].endswith("(anytime-valid)")
    assert rows[("mask", "wind=0.2")][6].endswith("(anytime-valid)")  # monitored, flown
    assert "anytime" not in rows[("off", "wind=0.1")][6]
    k, n = _fault(results, "wind=0.1")["collisions"], _fault(results, "wind=0.1")["episodes"]
    assert not met[6].startswith(f"{interval(k, n)[0]:.1%}")
    html = (root / "out" / "report.html").read_text()
    assert "stopped early" in html and "anytime-valid" in html
