"""The weighted sampler draws each episode from its own streams: chunking changes nothing."""

from __future__ import annotations

import numpy as np
import pytest

import assure.rare.sampler as sampler_module
from assure.evaluation.build import build_navigator
from assure.evaluation.runner import evaluate_config
from assure.rare.events import FailureEvent
from assure.rare.proposal import Mixture
from assure.rare.sampler import Setting, WeightedSampler
from assure.shield.faults import parse_faults

SPEC = "sensor-miss=0.05,wind=0.05"


def _setting() -> Setting:
    return Setting(build_navigator("heuristic", "mask"), 8, 8, parse_faults(SPEC),
                   FailureEvent.COLLISION, max_steps=60)


def _columns(batch) -> tuple[np.ndarray, ...]:
    return batch.failed, batch.log_weight, batch.events, batch.sites


def test_episodes_do_not_depend_on_batches_or_calls(monkeypatch):
    s = _setting()
    mix = Mixture.ladder(s.nominal())
    whole = WeightedSampler(s, seed=5).run(mix, 120)
    monkeypatch.setattr(sampler_module, "BATCH", 7)  # cut into batches of 7
    cut = WeightedSampler(s, seed=5).run(mix, 120)
    monkeypatch.setattr(sampler_module, "BATCH", 2000)
    parts = WeightedSampler(s, seed=5)
    pieces = [parts.run(mix, n) for n in (1, 40, 79)]  # successive calls
    for got in (_columns(cut), tuple(np.concatenate(c) for c in
                                     zip(*map(_columns, pieces), strict=True))):
        for a, b in zip(_columns(whole), got, strict=True):
            assert np.array_equal(a, b)
    assert whole.failed.any() and (whole.log_weight != 0).any()


def test_past_one_batch_the_nominal_episodes_are_still_evaluate_configs(monkeypatch):
    monkeypatch.setattr(sampler_module, "BATCH", 30)
    s = _setting()
    batch = WeightedSampler(s, seed=2).run(Mixture.single(s.nominal(), s.nominal()), 100)
    plain = evaluate_config(s.navigator, 8, 8, 100, 2, max_steps=60,
                            disturbance=parse_faults(SPEC))
    assert np.array_equal(batch.failed, plain.columns["outcome"] == "collision")
    assert batch.failed[30:].any()


@pytest.mark.parametrize("weights", [[0.5, 0.25, 0.25], [0.0, 1.0, 0.0], [0.05, 0.9, 0.05]])
def test_components_are_drawn_at_their_probabilities(weights):
    mix = Mixture(("sensor-miss",), np.array([0.01]), np.array([[0.01], [0.1], [0.3]]),
                  np.array(weights))
    u = np.random.default_rng(0).random(20000)
    rates = mix.draw(u)[:, 0]
    shares = [np.mean(rates == r) for r in (0.01, 0.1, 0.3)]
    assert np.allclose(shares, weights, atol=0.01)
    assert mix.draw(np.array([0.0, 1.0 - 1e-16]))[:, 0].tolist() == [
        [r for r, w in zip((0.01, 0.1, 0.3), weights, strict=True) if w > 0][0],
        [r for r, w in zip((0.01, 0.1, 0.3), weights, strict=True) if w > 0][-1]]
