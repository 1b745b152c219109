"""Units flown in bundles (one batch for several runs) give each unit its own columns."""

from __future__ import annotations

import pytest

import assure.training  # noqa: F401  (registers the policy-folder loader)
from assure.campaign.bundling import bundles, execute_bundle
from assure.campaign.units import Unit, execute
from assure.evaluation import bundle as bundle_module
from assure.results.layout_source import RandomLayouts
from assure.shield.faults import parse_faults

LSTM = "policies/ppo-lstm-16"


def _unit(navigator: str, shield: str, k: int, seed: int, n: int, fault: str = "none",
          size: int = 12, max_steps: int = 120, faults=None, start: int = 0) -> Unit:
    return Unit(navigator=navigator, navigator_path=navigator, navigator_sha256="",
                shield=shield, fault=fault, suite=f"paper-{size}-{k}",
                source=RandomLayouts(size, k, seed, start + n), start=start, stop=start + n,
                deterministic=False, max_steps=max_steps, kind="paper", campaign_seed=4,
                faults=faults)


def _same(got: dict, want: dict) -> None:
    assert list(got) == list(want)
    for key in want:
        assert got[key].dtype == want[key].dtype, key
        assert got[key].tolist() == want[key].tolist(), key


@pytest.mark.parametrize(("navigator", "shield"), [
    ("random", "off"), ("heuristic", "mask"), ("planner", "off"),
    (LSTM, "off"), (LSTM, "mask"), (LSTM, "mask+rta")])
def test_a_bundle_gives_every_unit_the_columns_it_has_alone(navigator, shield):
    units = (_unit(navigator, shield, 20, 1, 40), _unit(navigator, shield, 50, 2, 30),
             _unit(navigator, shield, 35, 3, 25, start=10))
    alone = [execute(u) for u in units]
    outcomes = {o for cols in alone for o in cols["outcome"].tolist()}
    assert "success" in outcomes and len(outcomes) > 1  # episodes end at different steps
    for got, want in zip(execute_bundle(units), alone, strict=True):
        _same(got, want)


SETTINGS = ("sensor-burst=0.2", "anomaly-stuck=0.3", "gps-noise=1", "wind=0.2",
            "phantom=0.1", "sensor-miss=0.1")


@pytest.mark.parametrize("shield", ["off", "mask"])
def test_fault_units_keep_their_own_fault_models_and_draws(shield):
    shared = parse_faults("sensor-burst=0.2")  # one model object, as the plan hands it out
    units = tuple(_unit(LSTM, shield, 30, 5, 30, fault=f) for f in SETTINGS) + (
        _unit(LSTM, shield, 30, 6, 30, "sensor-burst=0.2", faults=shared),
        _unit(LSTM, shield, 45, 7, 30, "sensor-burst=0.2", faults=shared))
    alone = [execute(u) for u in units]
    for got, want in zip(execute_bundle(units), alone, strict=True):
        _same(got, want)


def test_parts_sharing_a_stateful_model_would_differ_without_their_copies(monkeypatch):
    """The control: without each part's own copy, two runs' bursts share one memory."""
    shared = parse_faults("sensor-burst=0.3")
    units = (_unit(LSTM, "off", 30, 6, 40, "sensor-burst=0.3", faults=shared),
             _unit(LSTM, "off", 30, 8, 40, "sensor-burst=0.3", faults=shared))
    alone = [execute(u) for u in units]
    monkeypatch.setattr(bundle_module.copy, "deepcopy", lambda model: model)
    got = execute_bundle(units)
    assert any(g["steps"].tolist() != w["steps"].tolist()
               or g["outcome"].tolist() != w["outcome"].tolist()
               for g, w in zip(got, alone, strict=True))


def test_bundles_hold_one_navigator_shield_size_and_fault_presence_within_the_cap():
    units = [_unit("heuristic", "off", 20, s, 500) for s in range(5)] + [
        _unit("heuristic", "mask", 20, 9, 500), _unit("planner", "off", 20, 9, 500),
        _unit("heuristic", "off", 20, 9, 500, size=16),
        _unit("heuristic", "off", 20, 9, 500, fault="wind=0.1"),
        _unit("planner", "off", 20, 8, 500)]
    out = bundles(units, cap=1200)
    assert sorted(u.store_key for b in out for u in b) == sorted(u.store_key for u in units)
    assert [len(b) for b in out if b[0].navigator == "planner"] == [1, 1]  # never bundled
    for b in out:
        assert len({(u.navigator, u.shield, u.source.size, u.faults is None) for u in b}) == 1
        assert sum(u.stop - u.start for u in b) <= 1200
    sizes = [len(b) for b in out]
    assert sizes[0] == 2 and max(sizes) == 2  # five like units: 2 + 2 + 1 under the cap
    cost = [sum(u.stop - u.start for u in b) * b[0].source.size ** 2 for b in out]
    assert cost == sorted(cost, reverse=True)  # largest first


def _suite_unit(path, sha: str, n: int, fault: str = "none", start: int = 0) -> Unit:
    from assure.results.layout_source import SuiteFile

    return Unit(navigator=LSTM, navigator_path=LSTM, navigator_sha256="", shield="mask",
                fault=fault, suite=path.stem, source=SuiteFile(str(path), sha), start=start,
                stop=start + n, deterministic=False, max_steps=150)


@pytest.mark.parametrize("fault", ["none", "sensor-burst=0.2"])
def test_suite_units_of_mixed_grid_sizes_keep_their_layout_order(tmp_path, fault):
    from assure.fileio import sha256_file
    from assure.world.sampling import sample_layouts
    from assure.world.suite import save_suite

    mixed = [lay for pair in zip(sample_layouts((8, 8), 10, 12, 1).layouts(),
                                 sample_layouts((12, 12), 30, 12, 2).layouts(), strict=True)
             for lay in pair]  # sizes alternate, so each unit's columns must be put back
    a = save_suite(tmp_path / "a.json", mixed)
    b = save_suite(tmp_path / "b.json", sample_layouts((12, 12), 40, 20, 3).layouts())
    units = (_suite_unit(a, sha256_file(a), 16, fault, start=4),
             _suite_unit(b, sha256_file(b), 20, fault))
    out = bundles(units)
    assert len(out) == 1 and len(out[0]) == 2
    alone = [execute(u) for u in units]
    assert len(set(alone[0]["size"].tolist())) == 2
    for got, want in zip(execute_bundle(out[0]), alone, strict=True):
        _same(got, want)
