"""The fault study's configurations and suites, and the risk part's declared model: what the
config accepts, what it refuses (one line naming the key and the fix), and what the plan
makes of it (unit keys that move exactly when the assumption does)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from assure.campaign.config import load_campaign
from assure.campaign.plan import PreparedSuite, fault_layouts, plan_units
from assure.errors import InputError

RISK = {"shield": "mask+risk", "assume": "wind=0.05,sensor-miss=0.01", "risk_delta": 0.06}


def _write(tmp_path: Path, faults: dict | None = None, **over) -> Path:
    cfg = {"name": "t", "root": ".", "seed": 1, "max_steps": 40, "chunk": 10,
           "navigators": [{"name": "heuristic"}],
           "suites": [{"name": "tiny", "file": "tiny.json"}], "output": "out", **over}
    if faults is not None:
        cfg["faults"] = {"navigators": ["heuristic"], "settings": ["wind=0.1"], **faults}
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def _refused(tmp_path: Path, needle: str, faults: dict | None = None, **over) -> str:
    with pytest.raises(InputError, match=needle) as err:
        load_campaign(_write(tmp_path, faults, **over))
    text = str(err.value)
    assert "\n" not in text and text.startswith(str(tmp_path / "c.yaml")), text
    return text


@pytest.mark.parametrize(("faults", "needle"), [
    ({"size": 32, "obstacles": 128}, r"configurations: \[\{size: 32, obstacles: 128\}\]"),
    ({"configurations": []}, "at least 1"),
    ({"configurations": [{"size": 8, "obstacles": 63}]}, "do not fit"),
    ({"configurations": [{"size": 8, "obstacles": 4}, {"size": 8, "obstacles": 4}]},
     "listed twice"),
    ({"suites": ["missing"]}, "faults.suites: 'missing' is not one of the campaign's suites"),
    ({"suite_settings": ["wind=2"]}, "suite_settings.*wind=2"),
    ({"shields": ["mask+risk"]}, "faults.shields.0.*declare the disturbance model"),
    ({"shields": [{"shield": "mask", "assume": "wind=0.1"}]},
     r"drop it or write shield: mask\+risk"),
    ({"shields": [{**RISK, "assume": "gust=0.1"}]}, "assume.*'gust=0.1'"),
    ({"shields": [{**RISK, "assume": "wind=1.5"}]}, r"wind=1.5 must be in \[0, 1\)"),
    ({"shields": [{**RISK, "risk_delta": 1.0}]}, r"risk_delta.*must be in \(0, 1\)"),
    ({"shields": [{**RISK, "risk_delta": 0}]}, r"risk_delta.*must be in \(0, 1\)"),
    ({"shields": [{**RISK, "risk_fallback": "pray"}]}, "risk_fallback"),
])
def test_a_bad_fault_study_is_refused_naming_the_key_and_the_fix(
        tmp_path: Path, faults: dict, needle: str) -> None:
    _refused(tmp_path, needle, faults)


@pytest.mark.parametrize("setting", ["wind=2", "rain=0.1", "wind=0.1,wind=0.2"])
def test_a_bad_fault_setting_is_named_by_its_key_not_a_flag(tmp_path: Path,
                                                            setting: str) -> None:
    """A campaign-YAML user reads the key they wrote and the value, once; not --fault."""
    name = setting.split("=")[0]
    text = _refused(tmp_path, f"key 'faults.settings': '{name}", {"settings": [setting]})
    assert "--" not in text


def test_one_model_per_shield_mode(tmp_path: Path) -> None:
    other = {**RISK, "assume": "wind=0.1"}
    text = _refused(tmp_path, "declared with another model", {"shields": [RISK]},
                    navigators=[{"name": "heuristic", "shields": [other]}])
    assert "make them equal" in text


def test_a_candidate_with_the_risk_part_declares_its_model(tmp_path: Path) -> None:
    _refused(tmp_path, "candidates.0.*declare the disturbance model",
             candidates=[{"policy": "policies/p", "shield": "mask+risk"}])
    _refused(tmp_path, "candidates.0.*risk_delta.*must be in",
             candidates=[{"policy": "policies/p", "shield": "mask+risk",
                          "assume": "wind=0.05", "risk_delta": 2}])
    ok = load_campaign(_write(tmp_path, candidates=[
        {"policy": "policies/p", "shield": "mask+risk", "assume": "wind=0.05",
         "risk_delta": 0.06}]))
    assert ok.risk_models() == {"mask+risk": "wind=0.05,sensor-miss=0;delta=0.06;"
                                             "fallback=least-risky"}


def _suite(tmp_path: Path) -> PreparedSuite:
    from assure.campaign.plan import prepared_from_file
    from assure.world.sampling import sample_layouts
    from assure.world.suite import save_suite

    save_suite(tmp_path / "tiny.json", sample_layouts((8, 8), 4, 6, 5).layouts())
    return prepared_from_file("tiny", tmp_path / "tiny.json", 6)


def _fault_units(tmp_path: Path, **faults) -> list:
    cfg = load_campaign(_write(tmp_path, {
        "configurations": [{"size": 8, "obstacles": 4}, {"size": 8, "obstacles": 10,
                                                         "episodes": 7}],
        "episodes": 12, "suites": ["tiny"], "suite_settings": ["sensor-miss=0.1"], **faults}))
    units, _ = plan_units(cfg, tmp_path, [_suite(tmp_path)], quick=False)
    return [u for u in units if u.kind == "fault"]


def test_the_study_runs_every_configuration_and_its_suites(tmp_path: Path) -> None:
    units = _fault_units(tmp_path, shields=["off"])
    runs = {(u.suite, u.fault): 0 for u in units}
    for u in units:
        runs[(u.suite, u.fault)] += u.stop - u.start
    assert runs == {("fault-8-4", "none"): 12, ("fault-8-4", "wind=0.1"): 12,
                    ("fault-8-10", "none"): 7, ("fault-8-10", "wind=0.1"): 7,
                    ("fault-tiny", "none"): 6, ("fault-tiny", "sensor-miss=0.1"): 6}


def test_each_fault_spec_is_parsed_once_and_carried_by_its_units(tmp_path: Path,
                                                                 monkeypatch) -> None:
    """The plan parses each spec once per campaign; every unit of it carries the models to
    its worker (no unit parses again), and the models are not part of the unit's key."""
    import assure.campaign.plan as plan
    import assure.campaign.units as units_module

    calls: list[str] = []
    real = plan.parse_faults
    monkeypatch.setattr(plan, "parse_faults", lambda spec: calls.append(spec) or real(spec))
    monkeypatch.setattr(units_module, "parse_faults", lambda spec: pytest.fail(spec))
    units = _fault_units(tmp_path, shields=["off", "mask"])
    assert sorted(calls) == ["sensor-miss=0.1", "wind=0.1"]
    faulted = [u for u in units if u.fault != "none"]
    assert faulted and all(u.faults is not None for u in faulted)
    assert len({id(u.faults) for u in faulted}) == 2  # one FaultSet per spec, shared
    assert all(u.faults is None for u in units if u.fault == "none")
    assert "faults" not in faulted[0].spec()


def test_quick_runs_every_configuration_at_the_quick_episodes(tmp_path: Path) -> None:
    cfg = load_campaign(_write(tmp_path, {"configurations": [
        {"size": 8, "obstacles": 4}, {"size": 8, "obstacles": 10, "episodes": 700}]},
        quick={"fault_episodes": 3}))
    assert [(p.configuration, p.n) for p in fault_layouts(cfg, quick=True)] == [
        ("8/4", 3), ("8/10", 3)]


def test_a_changed_assumption_reruns_exactly_its_units(tmp_path: Path) -> None:
    base = {u.key: u for u in _fault_units(tmp_path, shields=["off", RISK])}
    windier = {u.key: u for u in _fault_units(
        tmp_path, shields=["off", {**RISK, "assume": "wind=0.1,sensor-miss=0.01"}])}
    moved = {u.shield for k, u in base.items() if k not in windier}
    assert moved == {"mask+risk"}
    assert all(u.risk for u in base.values() if u.shield == "mask+risk")
    kept = [u for u in base.values() if u.shield == "off"]
    assert kept and all(u.key in windier and not u.risk for u in kept)


def test_cli_refuses_a_bad_assumption_in_one_line_with_exit_2(run_cli, tmp_path: Path) -> None:
    cfg = _write(tmp_path, {"shields": [{**RISK, "assume": "wind=-0.1"}]})
    res = run_cli("run-campaign", "--config", str(cfg), "--out", str(tmp_path / "o"))
    assert res.code == 2 and "Traceback" not in res.err
    assert "faults.shields.0.assume" in res.err and len(res.err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_cli_candidate_with_the_risk_part_needs_a_declared_model(
        run_cli, tmp_path: Path) -> None:
    res = run_cli("run-campaign", "--config", str(_write(tmp_path)), "--out",
                  str(tmp_path / "o"), "--candidate", "policies/p@mask+risk")
    assert res.code == 2 and "declare the disturbance model" in res.err
    assert not (tmp_path / "o").exists()


def test_a_risk_candidate_flies_and_records_its_declared_model(tmp_path: Path) -> None:
    from assure.campaign.plan import declared_candidates
    from assure.results.candidate import Candidate

    cfg = load_campaign(_write(tmp_path, {"shields": ["off"]}, candidates=[
        {"policy": "policies/p", "shield": "mask+risk", "assume": "wind=0.02",
         "risk_delta": 0.05, "risk_fallback": "halt"}]))
    (cand,) = declared_candidates(cfg, None)
    assert cand.risk == "wind=0.02,sensor-miss=0;delta=0.05;fallback=halt"
    record = cand.to_dict()
    assert record["risk"] == {"assume": "wind=0.02,sensor-miss=0", "delta": 0.05,
                              "fallback": "halt"}
    assert Candidate.from_dict(record) == cand  # the gate reads back what was judged
    # --candidate with the risk part takes the model the config declares for that mode.
    (again,) = declared_candidates(cfg, ["policies/q@mask+risk"])
    assert again.risk == cand.risk


def test_the_declared_model_is_the_one_the_shield_flies(tmp_path: Path) -> None:
    # Not only recorded: a unit under a windier assumption masks more moves.
    from dataclasses import replace

    from assure.campaign.units import execute
    from assure.shield.risk_declaration import risk_text

    (unit,) = [u for u in _fault_units(tmp_path, shields=[RISK], settings=["wind=0.1"])
               if u.suite == "fault-8-10" and u.fault == "none"][:1]
    calm = execute(replace(unit, risk=risk_text("wind=0", 0.5, None)))
    windy = execute(replace(unit, risk=risk_text("wind=0.9", 0.05, "halt")))
    assert not (calm["outcome"] == windy["outcome"]).all() or not (
        calm["steps"] == windy["steps"]).all()
