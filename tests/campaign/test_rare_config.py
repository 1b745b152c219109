"""The campaign config's ``rare_events`` section: every bad value is refused in one line
naming the file, the key and the fix (exit 2 from the CLI), before anything flies."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from assure.campaign.config import load_campaign
from assure.errors import InputError

GOOD = {"navigator": "planner", "shield": "mask+memory", "size": 8, "obstacles": 8,
        "fault": "sensor-miss=0.001", "event": "collision", "episodes": 400,
        "confidence": 0.95, "min_ess": 30}


def _write(tmp_path: Path, entries: object, **over: object) -> Path:
    cfg = {"name": "t", "root": ".", "seed": 1, "navigators": [{"name": "heuristic"}],
           "output": "out", "rare_events": entries, **over}
    path = tmp_path / "c.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def test_the_good_entry_loads_with_its_defaults(tmp_path: Path) -> None:
    cfg = load_campaign(_write(tmp_path, [GOOD, {"navigator": "candidates", "size": 16,
                                                 "obstacles": 24, "fault": "wind=0.001"}]))
    first, second = cfg.rare_events
    assert (first.shield is not None and str(first.shield) == "mask+memory"
            and first.min_ess == 30)
    assert second.for_candidates and second.shield is None
    assert (second.event, second.episodes, second.confidence, second.min_ess) == (
        "collision", 2000, 0.95, 30.0)
    assert cfg.quick.rare_episodes == 200


# Each mutation of the good entry, and the reason its refusal must give.
MUTATIONS = [
    ({"episode": 400}, "rare_events.0.episode", "Extra inputs are not permitted"),
    ({"episodes": 0}, "rare_events.0.episodes", "greater than or equal to 1"),
    ({"episodes": 2.5}, "rare_events.0.episodes", "write a whole number"),
    ({"episodes": "400"}, "rare_events.0.episodes", "write a whole number"),
    ({"episodes": 10**9}, "rare_events.0.episodes", "less than or equal to"),
    ({"confidence": 1.0}, "rare_events.0.confidence", "strictly between 0 and 1"),
    ({"confidence": 0}, "rare_events.0.confidence", "strictly between 0 and 1"),
    ({"confidence": -0.5}, "rare_events.0.confidence", "strictly between 0 and 1"),
    ({"confidence": "high"}, "rare_events.0.confidence", "write a number"),
    ({"min_ess": 0.5}, "rare_events.0.min_ess", "at least 1"),
    ({"min_ess": True}, "rare_events.0.min_ess", "write a number"),
    ({"fault": "gps-noise=1"}, "rare_events.0.fault", "Gaussian noise.*cannot weight"),
    ({"fault": "anomaly-noise=0.5"}, "rare_events.0.fault", "Gaussian noise"),
    ({"fault": "sensor-miss=0"}, "rare_events.0.fault", "strictly between 0 and 1"),
    ({"fault": "sensor-miss=1"}, "rare_events.0.fault", "strictly between 0 and 1"),
    ({"fault": "none"}, "rare_events.0.fault", "give the fault model"),
    ({"fault": "gust=0.1"}, "rare_events.0.fault", "is not NAME=VALUE"),
    ({"fault": "sensor-miss=1.5"}, "rare_events.0.fault", r"'sensor-miss=1.5' must be in \[0, 1\]"),
    ({"event": "crash"}, "rare_events.0.event", "'crash' is not one of collision"),
    ({"size": 1}, "rare_events.0.size", "greater than or equal to 2"),
    ({"obstacles": 63}, "rare_events.0", "do not fit a 8x8 grid"),
    ({"obstacles": -1}, "rare_events.0.obstacles", "greater than or equal to 0"),
    ({"shield": "mask+wings"}, "rare_events.0.shield", "wings"),
    ({"shield": "mask+risk"}, "(top level)", "rare_events.0: shield mask.risk .*declares no "
     "model for it; declare one where a candidate or a navigator's shields list names it"),
    ({"navigator": " "}, "rare_events.0.navigator", "name a baseline, a policy folder"),
    ({"navigator": 3}, "rare_events.0.navigator", "write text"),
]


@pytest.mark.parametrize(("change", "key", "reason"), MUTATIONS,
                         ids=[f"{next(iter(c))}={next(iter(c.values()))!r}"
                              for c, _, _ in MUTATIONS])
def test_each_bad_value_is_refused_with_its_reason(tmp_path: Path, change: dict, key: str,
                                                   reason: str) -> None:
    path = _write(tmp_path, [{**GOOD, **change}])
    with pytest.raises(InputError, match=reason) as err:
        load_campaign(path)
    text = str(err.value)
    assert "\n" not in text and text.startswith(f"{path}: key '{key}"), text


@pytest.mark.parametrize(("entries", "over", "key", "reason"), [
    ([GOOD, GOOD], {}, "rare_events", "is listed twice; list it once"),
    ({"navigator": "planner"}, {}, "rare_events", "valid list"),
    ([{k: v for k, v in GOOD.items() if k != "fault"}], {}, "rare_events.0.fault",
     "Field required"),
    ([GOOD], {"quick": {"rare_episodes": 0}}, "quick.rare_episodes",
     "greater than or equal to 1"),
])
def test_the_section_as_a_whole_is_checked(tmp_path: Path, entries: object, over: dict,
                                           key: str, reason: str) -> None:
    path = _write(tmp_path, entries, **over)
    with pytest.raises(InputError, match=reason) as err:
        load_campaign(path)
    assert str(err.value).startswith(f"{path}: key '{key}'"), str(err.value)


def test_a_risk_shield_declared_elsewhere_in_the_campaign_is_accepted(tmp_path: Path) -> None:
    risk = {"shield": "mask+risk", "assume": "wind=0.05", "risk_delta": 0.06}
    cfg = load_campaign(_write(tmp_path, [{**GOOD, "shield": "mask+risk"}],
                               navigators=[{"name": "heuristic", "shields": [risk]}]))
    assert cfg.risk_models()["mask+risk"].startswith("wind=0.05")


def test_the_cli_refuses_with_exit_2_and_one_line(tmp_path: Path, run_cli) -> None:
    path = _write(tmp_path, [{**GOOD, "confidence": 1.5}])
    got = run_cli("run-campaign", "--config", str(path), "--out", str(tmp_path / "out"))
    assert got.code == 2 and got.err.count("\n") == 1, got.err
    assert "rare_events.0.confidence" in got.err and "strictly between 0 and 1" in got.err
    assert not (tmp_path / "out").exists()


def test_a_navigator_that_is_not_there_is_refused_before_anything_flies(
        tmp_path: Path, run_cli) -> None:
    path = _write(tmp_path, [{**GOOD, "navigator": "policies/missing"}])
    got = run_cli("run-campaign", "--config", str(path), "--out", str(tmp_path / "out"))
    assert got.code == 2 and got.err.count("\n") == 1, got.err
    assert "rare_events.0: navigator 'policies/missing'" in got.err and "fix the name" in got.err
    assert not (tmp_path / "out").exists()
