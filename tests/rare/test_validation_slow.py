"""Importance sampling against brute force, on a setting where brute force is cheap."""

from __future__ import annotations

import math

import pytest

from assure.evaluation.build import build_navigator
from assure.rare.estimate import RareOptions, estimate_rare
from assure.rare.events import FailureEvent
from assure.rare.proposal import Mixture
from assure.rare.sampler import Setting, WeightedSampler
from assure.shield.faults import parse_faults


@pytest.mark.slow
def test_estimates_from_several_seeds_agree_with_30000_plain_episodes():
    s = Setting(build_navigator("planner", "mask+memory"), 8, 8,
                parse_faults("sensor-miss=0.004"), FailureEvent.COLLISION, max_steps=100)
    plain = WeightedSampler(s, seed=99).run(Mixture.single(s.nominal(), s.nominal()), 30000)
    p_mc = plain.failed.mean()
    se_mc = math.sqrt(p_mc * (1 - p_mc) / 30000)
    assert 1e-3 < p_mc < 1e-2
    inside = 0
    for seed in range(4):
        r = estimate_rare(s, RareOptions(2500), seed=seed)
        assert r.degenerate is None, r.degenerate
        assert abs(r.estimate - p_mc) < 3 * math.hypot(r.std_error, se_mc)
        inside += r.interval[0] <= p_mc <= r.interval[1]
        assert r.mc_episodes_per_episode > 3  # and it is cheaper than brute force
    assert inside >= 3
