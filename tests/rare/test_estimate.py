"""The estimator: adapts, estimates, and refuses a bound on degenerate weights."""

from __future__ import annotations

import math

import pytest

from assure.errors import InputError
from assure.evaluation.build import build_navigator
from assure.rare.estimate import RareOptions, estimate_rare
from assure.rare.events import FailureEvent
from assure.rare.sampler import Setting
from assure.shield.faults import parse_faults


def _setting(spec: str, shield: str = "mask+memory", event: str = "collision") -> Setting:
    return Setting(build_navigator("planner", shield), 8, 8, parse_faults(spec),
                   FailureEvent(event), max_steps=100)


def test_adaptation_finds_a_failure_too_rare_for_its_budget_at_nominal_rates():
    r = estimate_rare(_setting("sensor-miss=0.0005"), RareOptions(2000), seed=0)
    assert r.degenerate is None, r.degenerate
    assert r.adapt_episodes == 400 and r.stages[0].failures >= 10 and r.failures >= 30
    # The pilot moved probability from the equal share to the rates that see failures.
    comps = r.proposal["components"]
    assert max(c["weight"] for c in comps) > 2 / 11
    assert max(comps, key=lambda c: c["weight"])["rates"]["sensor-miss"] > 0.01
    lo, hi = r.interval
    assert 0 < lo < r.estimate < hi < r.upper * 1.5 and r.upper < hi
    # Far below what its own 1600 episodes could see at nominal rates.
    assert r.estimate < 5e-3 and r.mc_episodes_per_episode > 10


def test_a_fixed_proposal_skips_adaptation_and_the_nominal_one_is_plain_monte_carlo():
    s = _setting("sensor-miss=0.05")
    r = estimate_rare(s, RareOptions(600, proposal={}), seed=1)
    assert r.stages == [] and r.adapt_episodes == 0 and r.episodes == 600
    assert r.proposal == {"components": [{"rates": r.nominal, "weight": 1.0}]}
    assert r.weight_mean == 1.0
    assert r.estimate == r.failures / 600
    assert math.isclose(r.std_error, math.sqrt(r.estimate * (1 - r.estimate) / 599))


def test_no_failure_at_all_gets_no_bound():
    # Under the mask a phantom obstacle can cost paths, never a collision.
    r = estimate_rare(_setting("phantom=0.05", shield="mask"), RareOptions(400), seed=0)
    assert r.failures == 0 and r.interval is None and r.upper is None
    assert "no failure" in r.degenerate


def test_weights_carried_by_a_few_episodes_get_no_bound():
    # A proposal far from nominal: every episode misses often, a few weights dominate.
    s = _setting("sensor-miss=0.001")
    r = estimate_rare(s, RareOptions(400, proposal={"sensor-miss": 0.9}), seed=0)
    assert r.failures > 100 and r.ess < 30
    assert r.interval is None and "weights degenerate" in r.degenerate
    ok = estimate_rare(s, RareOptions(400, proposal={"sensor-miss": 0.9}, min_ess=1), seed=0)
    assert ok.degenerate is None and ok.interval is not None  # the same run, bar lowered


@pytest.mark.parametrize(("kw", "needle"), [
    ({"episodes": 0}, "budget must be at least 1"),
    ({"episodes": 100, "confidence": 1.0}, "strictly between 0 and 1"),
    ({"episodes": 100, "confidence": 0.0}, "strictly between 0 and 1"),
    ({"episodes": 100, "min_ess": 0.5}, "at least 1"),
])
def test_bad_options_are_refused(kw, needle):
    with pytest.raises(InputError, match=needle):
        RareOptions(**kw)


def test_timeout_on_solvable_counts_only_solvable_layouts():
    import numpy as np

    cols = {"outcome": np.array(["timeout", "timeout", "success"], dtype=object),
            "optimal": np.array([5, -1, 3])}
    assert FailureEvent.TIMEOUT_SOLVABLE.happened(cols).tolist() == [True, False, False]
    assert FailureEvent.TIMEOUT.happened(cols).tolist() == [True, True, False]
