"""Seed spread: per-column mean, min, max and Student-t 95% interval."""

from __future__ import annotations

import pytest

from assure.training.spread import column_spread, spread


def test_three_seeds_give_a_t_interval_around_the_mean() -> None:
    s = spread([1990, 1996, 2002])
    assert s["mean"] == 1996 and s["min"] == 1990 and s["max"] == 2002
    assert s["std"] == pytest.approx(6.0)
    half = 4.303 * 6.0 / 3 ** 0.5
    assert s["ci95"] == pytest.approx([1996 - half, 1996 + half])


def test_one_seed_has_no_interval_and_columns_must_agree() -> None:
    assert spread([5])["ci95"] is None
    assert [c["max"] for c in column_spread([[1, 2], [3, 0]])] == [3, 2]
    with pytest.raises(ValueError):
        column_spread([[1, 2], [3]])


def test_twelve_seeds_take_students_t_with_eleven_degrees_of_freedom_not_the_normal():
    values = [float(v) for v in range(12)]
    out = spread(values)
    half = (out["ci95"][1] - out["ci95"][0]) / 2
    se = out["std"] / 12 ** 0.5
    assert half / se == pytest.approx(2.201, abs=1e-3)  # 1.96 would be 11% too narrow
