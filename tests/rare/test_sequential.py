"""The anytime-valid bounds: they hold at every look; fixed-n bounds looked at often do not."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from assure.errors import InputError
from assure.rare.sequential import ConfidenceSequence, decide, stopping_time
from assure.safety.stats import interval

CS = ConfidenceSequence(alpha=0.05)


def test_the_bounds_hold_the_observed_rate_and_are_wider_than_fixed_n():
    for k, n in ((0, 10), (3, 100), (50, 100), (100, 100), (1, 2000)):
        lo, hi = CS.bounds(k, n)
        cp_lo, cp_hi = interval(k, n)
        assert lo <= k / n <= hi and lo <= cp_lo and hi >= cp_hi
    assert CS.bounds(0, 2000)[0] == 0.0 and CS.bounds(7, 7)[1] == 1.0
    assert abs(CS.bounds(0, 2000)[1] - np.log(2001 / 0.05) / 2000) < 1e-4


def _ever_excluded(p: float, looks: np.ndarray, runs: np.ndarray,
                   bound: Callable[[int, int], tuple[float, float]]) -> float:
    """Share of runs whose bounds exclude the true p at some look."""
    k = runs.cumsum(axis=1)[:, looks - 1]
    missed = np.zeros(len(runs), dtype=bool)
    for j, n in enumerate(looks):
        for kk in np.unique(k[:, j]):
            lo, hi = bound(int(kk), int(n))
            if not lo <= p <= hi:
                missed |= k[:, j] == kk
    return float(missed.mean())


def test_looking_every_25_episodes_keeps_the_error_rate_and_fixed_n_bounds_do_not():
    rng = np.random.default_rng(0)
    p, looks = 0.05, np.arange(25, 2001, 25)
    runs = rng.random((1000, 2000)) < p
    anytime = _ever_excluded(p, looks, runs, CS.bounds)
    naive = _ever_excluded(p, looks, runs, interval)  # Clopper-Pearson at every look
    assert anytime <= 0.05
    assert naive > 0.1  # the same peeking with a fixed-n interval: the test is not vacuous


def test_decide_and_stopping_time():
    assert decide(CS, 0, 2000, 0.01, at_most=True) == "met"
    assert decide(CS, 0, 100, 0.01, at_most=True) is None
    assert decide(CS, 60, 100, 0.2, at_most=True) == "failed"
    assert decide(CS, 100, 100, 0.9, at_most=False) == "met"
    assert decide(CS, 10, 100, 0.9, at_most=False) == "failed"
    n, verdict = stopping_time(CS, [False] * 2000, 0.01, at_most=True, every=100)
    assert verdict == "met" and n % 100 == 0 and n < 2000
    assert stopping_time(CS, [False] * 50, 0.01, at_most=True) == (50, None)


@pytest.mark.parametrize("kw", [{"alpha": 0.0}, {"alpha": 1.0}, {"a": 0.0}, {"b": -1.0}])
def test_bad_parameters_are_refused(kw):
    with pytest.raises(InputError):
        ConfidenceSequence(**kw)
