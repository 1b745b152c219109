"""Clopper-Pearson bounds against closed forms and published values."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.stats import binom

from assure.safety.stats import (
    clopper_pearson,
    format_probability,
    interval,
    lower_bound,
    upper_bound,
)


@pytest.mark.parametrize("n", [1, 10, 2000, 16_000, 100_000])
@pytest.mark.parametrize("confidence", [0.9, 0.95, 0.99])
def test_zero_failures_match_the_closed_form(n: int, confidence: float) -> None:
    assert upper_bound(0, n, confidence) == pytest.approx(1 - (1 - confidence) ** (1 / n),
                                                          rel=1e-9)


def test_zero_in_16000_is_the_papers_scale_figure() -> None:
    assert upper_bound(0, 16_000) == pytest.approx(1.872e-4, rel=1e-3)
    assert format_probability(upper_bound(0, 16_000)) == "1.9e-4"


@pytest.mark.parametrize("n", [5, 300, 2000])
def test_all_successes_lower_bound_closed_form(n: int) -> None:
    assert lower_bound(n, n, 0.95) == pytest.approx(0.05 ** (1 / n), rel=1e-9)
    assert upper_bound(n, n) == 1.0 and lower_bound(0, n) == 0.0


def test_two_sided_known_values() -> None:
    # Clopper & Pearson (1934) style tables: 5 of 10 at 95% is (0.1871, 0.8129).
    lo, hi = interval(5, 10, 0.95)
    assert lo == pytest.approx(0.187086, abs=1e-6) and hi == pytest.approx(0.812914, abs=1e-6)
    # 1 of 20 at 95%: the lower end has the closed form 1 - 0.975 ** (1 / 20).
    lo, _ = interval(1, 20, 0.95)
    assert lo == pytest.approx(1 - 0.975 ** (1 / 20), rel=1e-9)


@pytest.mark.parametrize(("k", "n"), [(1, 20), (7, 50), (40, 2000), (1990, 2000)])
def test_bounds_solve_the_binomial_tail_equations(k: int, n: int) -> None:
    # The defining property, checked with the binomial distribution rather than beta.
    lo, hi = interval(k, n, 0.95)
    assert binom.cdf(k, n, hi) == pytest.approx(0.025, rel=1e-6)
    assert binom.sf(k - 1, n, lo) == pytest.approx(0.025, rel=1e-6)
    assert binom.cdf(k, n, upper_bound(k, n, 0.95)) == pytest.approx(0.05, rel=1e-6)


def test_one_sided_is_tighter_than_two_sided() -> None:
    lo2, hi2 = interval(3, 100)
    assert lower_bound(3, 100) > lo2 and upper_bound(3, 100) < hi2
    assert clopper_pearson(3, 100, sided="upper") == (0.0, upper_bound(3, 100))
    assert clopper_pearson(3, 100, sided="lower") == (lower_bound(3, 100), 1.0)


@pytest.mark.parametrize(("k", "n", "c"), [(-1, 10, 0.95), (11, 10, 0.95), (0, 0, 0.95),
                                           (1, 10, 1.0), (1.5, 10, 0.95)])
def test_bad_arguments_raise(k, n, c) -> None:
    with pytest.raises(ValueError):
        upper_bound(k, n, c)


def test_sided_must_be_known() -> None:
    with pytest.raises(ValueError):
        clopper_pearson(1, 10, sided="left")


@given(st.integers(1, 5000), st.data())
@settings(max_examples=60, deadline=None)
def test_bounds_bracket_the_rate_and_grow_with_k(n: int, data) -> None:
    k = data.draw(st.integers(0, n))
    lo, hi = lower_bound(k, n), upper_bound(k, n)
    assert 0.0 <= lo <= k / n <= hi <= 1.0
    if k < n:
        assert upper_bound(k + 1, n) > hi and lower_bound(k + 1, n) > lo
