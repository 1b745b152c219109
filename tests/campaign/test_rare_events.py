"""The campaign's rare-event phase: results.json's ``rare_events`` section holds exactly the
figures of the ``assure estimate`` command each record names, a refusal on degenerate
weights stays a refusal (in the results, the notes and the report), a resumed campaign
re-runs no estimate, and ``--quick`` cuts the budgets."""

from __future__ import annotations

import json
import shlex
import shutil
from pathlib import Path

import jsonschema
import pytest
import yaml

from assure.campaign.run import run_campaign
from assure.errors import InputError
from assure.rare.estimate import METHOD
from assure.results.campaign_results import CampaignResults
from assure.results.rare_section import RareEstimateRecord, RareEventsSection

SCHEMA = json.loads((Path(__file__).parents[2] / "docs" / "results.schema.json").read_text())

OK = {"navigator": "planner", "shield": "mask+memory", "size": 16, "obstacles": 24,
      "fault": "sensor-miss=0.001", "episodes": 600, "min_ess": 10}
"""An estimate with a bound: 51 failures carry an ESS of 20 (seed 4, 200 steps)."""
DEGENERATE = {**OK, "fault": "sensor-miss=0.002", "episodes": 300, "min_ess": 1000}
"""The same kind of estimate held to an ESS it cannot reach: the estimator refuses."""
CANDIDATES = {"navigator": "candidates", "size": 8, "obstacles": 4, "fault": "wind=0.05",
              "episodes": 100}


def _project(root: Path, policy: Path) -> Path:
    root.mkdir(parents=True)
    shutil.copytree(policy, root / "policies" / "tiny")
    cfg = {"name": "rare", "seed": 4, "max_steps": 200, "chunk": 50,
           "navigators": [{"name": "planner"}],
           "candidates": [{"policy": "policies/tiny", "shield": "mask+rta"}],
           "paper": {"episodes": 10, "configurations": [[8, 6]]}, "controls": None,
           "rare_events": [OK, DEGENERATE, CANDIDATES],
           "quick": {"episodes": 5, "rare_episodes": 50}, "output": "out"}
    (root / "campaign.yaml").write_text(yaml.safe_dump(cfg))
    return root / "campaign.yaml"


@pytest.fixture(scope="module")
def campaign(tmp_path_factory: pytest.TempPathFactory, mlp_policy: Path) -> Path:
    config = _project(tmp_path_factory.mktemp("rare") / "project", mlp_policy)
    run_campaign(config, out=config.parent / "out")
    return config


def _results(config: Path) -> dict:
    return json.loads((config.parent / "out" / "results.json").read_text())


def test_the_section_follows_the_schema_and_round_trips(campaign: Path) -> None:
    results = _results(campaign)
    jsonschema.validate(results, SCHEMA)
    section = RareEventsSection.from_dict(results["rare_events"])
    assert section.to_dict() == results["rare_events"]
    typed = CampaignResults.from_dict(results)
    assert typed.to_dict() == results and typed.rare_events_section() == section
    with pytest.raises(InputError, match="rare_events must be an object of method and estimates"):
        CampaignResults.from_dict({**results, "rare_events": {"method": METHOD}})
    props = SCHEMA["properties"]["rare_events"]["properties"]["estimates"]["items"]
    assert set(props["properties"]) == set(props["required"]) == set(
        RareEstimateRecord.__dataclass_fields__)
    bad = {**results["rare_events"]["estimates"][0], "extra": 1}
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate({**results, "rare_events": {**results["rare_events"],
                                                         "estimates": [bad]}}, SCHEMA)


def test_entries_become_estimates_in_config_order(campaign: Path) -> None:
    ok, refused, cand = RareEventsSection.from_dict(_results(campaign)["rare_events"]).estimates
    assert [e.entry for e in (ok, refused, cand)] == [0, 1, 2]
    assert (ok.navigator, ok.shield, ok.candidate, ok.seed, ok.budget) == (
        "planner", "mask+memory", None, 4, 600)
    assert ok.spent == 600 and ok.adapt_episodes == 120
    assert ok.degenerate is None and ok.interval is not None and ok.upper is not None
    assert ok.interval[0] < ok.estimate < ok.upper < ok.interval[1] and ok.ess >= 10
    # The candidate behind its deployed shield, named as the campaign names it.
    assert (cand.navigator, cand.candidate, cand.shield) == (
        "policies/tiny", "policies/tiny@mask+rta", "mask+rta")


def test_a_refusal_on_degenerate_weights_stays_a_refusal(campaign: Path) -> None:
    results = _results(campaign)
    refused = RareEventsSection.from_dict(results["rare_events"]).estimates[1]
    assert refused.interval is None and refused.upper is None
    assert refused.degenerate.startswith("weights degenerate")
    assert refused.refused == "degenerate weights" and refused.failures > 0
    (note,) = [n for n in results["notes"] if n.startswith("rare_events.1: ")]
    assert note.startswith("rare_events.1: planner behind mask+memory under sensor-miss=0.002: "
                           "no bound: weights degenerate")
    assert "raise rare_events.1.episodes" in note  # the campaign's key, not the CLI's flag
    html = (campaign.parent / "out" / "report.html").read_text(encoding="utf-8")
    body = html.split('<section id="rare-events">')[1].split("</section>")[0]
    assert "refused: degenerate weights" in body
    assert body.count("<tr>") == 1 + 3 and "importance sampling over per-step fault" in body
    # A record that claims a bound beside its refusal is refused on reading.
    forged = {**results["rare_events"]["estimates"][1], "upper": 0.01, "interval": [0, 0.01]}
    with pytest.raises(InputError, match="exactly when it was not refused"):
        RareEstimateRecord.from_dict(forged)


def test_the_figures_are_those_of_the_command_each_record_names(
        campaign: Path, run_cli, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(campaign.parent)  # the commands run from the campaign's root
    for record in _results(campaign)["rare_events"]["estimates"]:
        got = run_cli(*shlex.split(record["command"])[1:], "--json")
        assert got.code == (1 if record["degenerate"] else 0), got.err
        direct = json.loads(got.out)
        for key in ("navigator", "shield", "size", "seed"):
            assert direct.pop(key) == record[key]
        assert direct.pop("n_obstacles") == record["n_obstacles"]
        direct.pop("method")
        assert {k: record[k] for k in direct} == direct


def test_a_resumed_campaign_re_runs_no_estimate(campaign: Path,
                                                monkeypatch: pytest.MonkeyPatch) -> None:
    before = _results(campaign)

    def refuse(*_: object, **__: object) -> None:
        raise AssertionError("a stored estimate was made again")

    monkeypatch.setattr("assure.rare.estimate.estimate_rare", refuse)
    outcome = run_campaign(campaign, out=campaign.parent / "out")
    assert outcome.n_units_run == 0
    assert outcome.results["rare_events"] == before["rare_events"]


def test_quick_cuts_every_budget(campaign: Path) -> None:
    outcome = run_campaign(campaign, quick=True, out=campaign.parent / "quick")
    estimates = outcome.results["rare_events"]["estimates"]
    assert [e["budget"] for e in estimates] == [50, 50, 50]
    assert all(e["episodes"] + e["adapt_episodes"] == 50 for e in estimates)


def test_a_campaign_without_rare_events_writes_null(tmp_path: Path) -> None:
    config = tmp_path / "c.yaml"
    config.write_text(yaml.safe_dump({"name": "none", "navigators": [{"name": "planner"}],
                                      "paper": {"episodes": 4, "configurations": [[6, 2]]},
                                      "output": "out"}))
    outcome = run_campaign(config, out=tmp_path / "out")
    assert outcome.results["rare_events"] is None
    jsonschema.validate(outcome.results, SCHEMA)


def test_a_rare_criterion_judges_the_campaigns_own_records(campaign: Path,
                                                           tmp_path: Path) -> None:
    # The records the phase writes are what a `rare` criterion reads: a bound the campaign
    # recorded passes the check against estimate + z * std error, the candidate's own
    # estimate is selected by `candidate`/`deployed`, and its refusal is no evidence.
    from assure.results.candidate import Candidate
    from assure.safety.case import candidate_view
    from assure.safety.requirements import load_requirements
    from assure.safety.verdicts import check_requirements

    results = _results(campaign)
    evidence = json.loads((campaign.parent / "out" / "evidence.json").read_text())
    shipped = evidence["cases"][0]["requirements"]["REQ-018"]
    assert shipped["verdict"] == "no-evidence"  # no estimate at sensor-miss=0.001 on 16/24
    assert "no rare-event estimate matches" in shipped["items"][0]["sentence"]
    reqs = tmp_path / "reqs.yaml"
    reqs.write_text(yaml.safe_dump({"requirements": [{
        "id": "REQ-001", "statement": "s", "rationale": "r", "ffa_rows": ["FFA-1"],
        "verification": ["simulation campaign"], "required": False, "criteria": [
            {"id": "REQ-001.1", "kind": "rare", "select": {"navigator": ["planner"],
                                                          "fault": ["sensor-miss=0.001"]},
             "max_upper": 0.9, "min_episodes": 1, "min_ess": 1},
            {"id": "REQ-001.2", "kind": "rare", "select": {
                "navigator": ["candidate"], "shield": ["deployed"], "fault": ["wind=0.05"]},
             "max_upper": 0.9, "min_episodes": 1, "min_ess": 1}]}]}))
    (cand,) = [Candidate.from_dict(c) for c in results["candidates"]]
    case = check_requirements(load_requirements(reqs), candidate_view(results, cand))
    planner, own = case.get("REQ-001").items
    assert planner.verdict == "holds", planner.sentence
    assert planner.bound == pytest.approx(results["rare_events"]["estimates"][0]["upper"])
    assert own.details["candidate"] == cand.name and own.details["shield"] == "mask+rta"
    assert own.verdict == "no-evidence" and "refused a bound" in own.sentence
