"""Non-inferiority of a candidate against a baseline: score bounds, Holm, layout regressions."""

from __future__ import annotations

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from assure.errors import InputError
from assure.gate.intervals import PairedTable, paired_limits, unpaired_limits
from assure.gate.layout_regressions import layout_regressions
from assure.gate.noninferiority import Counts, RunPair, Status, compare_runs, lower_bound

Z95 = 1.959963984540054
"""Two-sided 95% (the published tables' level)."""


def unpaired(cand: tuple[int, int], base: tuple[int, int], **kw) -> RunPair:
    return RunPair("run", Counts(*cand), Counts(*base), paired=False, **kw)


def episodes(n_success: int, n: int) -> list[bool]:
    return [True] * n_success + [False] * (n - n_success)


# The test vectors: margin 0.01, alpha 0.05 (both the defaults).

def test_unpaired_1975_of_2000_against_2000_of_2000_fails():
    (c,) = compare_runs([unpaired((1975, 2000), (2000, 2000))])
    assert c.status is Status.INFERIOR and c.lower == pytest.approx(-0.0173, abs=1e-4)


def test_unpaired_18_of_20_against_1960_of_2000_is_not_a_pass():
    (c,) = compare_runs([unpaired((18, 20), (1960, 2000), min_episodes=1)])
    assert c.status is Status.INSUFFICIENT and not c.passes
    (c,) = compare_runs([unpaired((18, 20), (1960, 2000))])  # below min_episodes as well
    assert c.status is Status.INSUFFICIENT and c.lower == pytest.approx(-0.2417, abs=1e-4)


def test_unpaired_1990_of_2000_against_1985_of_2000_passes():
    (c,) = compare_runs([unpaired((1990, 2000), (1985, 2000))])
    assert c.passes and c.lower == pytest.approx(-0.0017, abs=1e-4)
    assert c.method == "unpaired-newcombe" and c.alpha == 0.05


@pytest.mark.parametrize("rate", [0.0, 1.0, 0.5, 0.93, 0.999, 0.01])
def test_paired_identical_outcomes_on_2000_episodes_pass_whatever_the_rate(rate):
    outcomes = episodes(round(rate * 2000), 2000)
    (c,) = compare_runs([RunPair("run", outcomes, list(outcomes))])
    assert c.passes and c.method == "paired-tango-exact"
    assert -0.002 < c.lower < 0.0  # a bound, not a Wald interval of zero width


@pytest.mark.parametrize("base_successes", [2000, 1900, 1500])
def test_paired_30_lost_and_none_gained_of_2000_fail(base_successes):
    base = episodes(base_successes, 2000)
    cand = [False] * 30 + base[30:]
    (c,) = compare_runs([RunPair("run", cand, base)])
    assert c.status is Status.INFERIOR and c.table == PairedTable(
        base_successes - 30, 0, 30, 2000 - base_successes)
    assert c.lower < -0.015


def test_twenty_identical_episodes_are_insufficient():
    same = episodes(20, 20)
    for min_episodes in (1, 100):  # too small by the bound, and by the minimum
        (c,) = compare_runs([RunPair("tiny", same, list(same), min_episodes=min_episodes)])
        assert c.status is Status.INSUFFICIENT and not c.passes


def test_holm_fails_a_borderline_family_that_would_pass_unadjusted():
    # 1977/2000 against 1985/2000 has p = 0.033: above 0.05/2, below 0.05.
    one = unpaired((1977, 2000), (1985, 2000))
    assert compare_runs([one])[0].passes
    family = compare_runs([one, RunPair("other", one.candidate, one.baseline, paired=False)])
    assert [c.status for c in family] == [Status.INFERIOR, Status.INFERIOR]
    assert all(c.alpha == 0.025 and c.lower < -0.01 for c in family)


def test_holm_steps_down_after_a_clear_pass():
    clear = unpaired((1990, 2000), (1985, 2000))
    borderline = RunPair("borderline", Counts(1977, 2000), Counts(1985, 2000), paired=False)
    first, second = compare_runs([borderline, clear])
    assert first.passes and first.alpha == 0.05  # ranked second of two: level alpha / 1
    assert second.passes and second.alpha == 0.025


def test_a_missing_or_failing_run_fails_the_family_and_keeps_input_order():
    ok = unpaired((1990, 2000), (1985, 2000))
    missing = RunPair(("edge-cases", "mask", "none"), None, Counts(40, 40), paired=False)
    results = compare_runs([missing, ok])
    assert [c.status for c in results] == [Status.MISSING, Status.PASS]
    assert results[0].lower is None and "did not" in results[0].sentence()
    assert results[0].sentence().startswith("edge-cases / mask / none: missing")


def test_the_p_value_inverts_the_bound():
    pair = unpaired((1977, 2000), (1985, 2000))
    (c,) = compare_runs([pair])
    assert 0.025 < c.p_value < 0.05
    assert lower_bound(pair, c.p_value) == pytest.approx(-0.01, abs=1e-9)


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 40), st.integers(0, 40), st.integers(0, 40), st.integers(0, 40))
def test_a_stricter_level_never_raises_the_bound(a, b, c, d):
    """What the bisection of the p-value relies on (paired, and unpaired on the margins)."""
    table = PairedTable(a, b, c, d)
    if table.n == 0:
        return
    zs = (0.0, 0.5, 1.0, 1.645, 1.96, 2.5, 3.5, 6.0)
    for bounds in ([paired_limits(table, z)[0] for z in zs],
                   [unpaired_limits(table.candidate, table.n, table.baseline, table.n, z)[0]
                    for z in zs]):
        assert all(x >= y - 1e-12 for x, y in zip(bounds, bounds[1:], strict=False))


# Published worked examples (two-sided 95% limits, 4 decimals).

@pytest.mark.parametrize("k1, n1, k2, n2, lower, upper", [
    # Newcombe (1998), Statistics in Medicine 17, 873-890, Table II, method 10.
    (56, 70, 48, 80, 0.0524, 0.3339),
    (9, 10, 3, 10, 0.1705, 0.8090),
    (6, 7, 2, 7, 0.0582, 0.8062),
    (5, 56, 0, 29, -0.0381, 0.1926),
    (0, 10, 0, 20, -0.1611, 0.2775),
    (10, 10, 0, 20, 0.6791, 1.0000),
    # Perondi et al. (2004) in Fagerland, Lydersen and Laake, Statistical Analysis of
    # Contingency Tables (2017), ch. 4: Newcombe hybrid score 0.1765 (0.0189 to 0.3404).
    (7, 34, 1, 34, 0.0189, 0.3404),
])
def test_unpaired_limits_agree_with_published_examples(k1, n1, k2, n2, lower, upper):
    lo, hi = unpaired_limits(k1, n1, k2, n2, Z95)
    assert (round(lo, 4), round(hi, 4)) == (lower, upper)


def test_paired_limits_agree_with_a_published_example():
    # Cavo et al. (2012) in Fagerland, Lydersen and Laake, Statistical Analysis of
    # Contingency Tables (2017), ch. 8, "Newcombe square-and-add" (Newcombe's paired
    # method 10): table [[59, 6], [16, 80]], estimate -0.0621 (95% CI -0.1186 to -0.0046).
    lo, hi = paired_limits(PairedTable(both=59, gained=6, lost=16, neither=80), Z95)
    assert (round(lo, 4), round(hi, 4)) == (-0.1186, -0.0046)


def test_results_serialise_and_read_as_one_line():
    (c,) = compare_runs([RunPair(("paper-16", "mask", "none"), episodes(50, 2000),
                                 episodes(50, 2000))])
    data = json.loads(json.dumps(c.to_dict()))
    assert data["status"] == "pass" and data["key"] == ["paper-16", "mask", "none"]
    assert data["table"] == {"both": 50, "gained": 0, "lost": 0, "neither": 1950}
    assert "\n" not in c.sentence() and "95% lower bound" in c.sentence()


@pytest.mark.parametrize("pair, alpha, needle", [
    (RunPair("r", episodes(5, 10), episodes(5, 11)), 0.05, "same episodes"),
    (RunPair("r", Counts(5, 10), Counts(5, 10)), 0.05, "per-episode"),
    (unpaired((11, 10), (5, 10)), 0.05, "successes"),
    (unpaired((5, 10), (5, 10), margin=-0.1), 0.05, "margin"),
    (unpaired((5, 10), (5, 10)), 0.7, "alpha"),
    (RunPair("r", [], []), 0.05, "no episodes"),
])
def test_bad_input_is_an_input_error(pair, alpha, needle):
    with pytest.raises(InputError, match=needle):
        compare_runs([pair], alpha)


def test_a_layout_the_baseline_always_solved_and_the_candidate_failed_is_named():
    base = [("a", True), ("a", True), ("b", True), ("c", False), ("c", True), ("d", True)]
    cand = [("a", True), ("a", False), ("b", True), ("c", False), ("c", False)]
    found = layout_regressions(cand, base)
    assert [r.layout for r in found] == ["a", "d"]
    assert found[0].candidate == Counts(1, 2) and found[0].baseline == Counts(2, 2)
    assert "did not run" in found[1].sentence()
    assert layout_regressions(base, base) == []


def test_supported_margin_sizes_runs():
    from assure.gate.noninferiority import supported_margin

    assert supported_margin(20, 20) > 0.1  # why 20 identical episodes are insufficient
    assert supported_margin(2000, 2000) < 0.002
    assert supported_margin(1000, 2000, paired=False) > supported_margin(1000, 2000)
    # Holm over ten runs judges the first at 0.005: a perfect run then needs ~660 episodes.
    assert supported_margin(700, 700, alpha=0.005) < 0.01 < supported_margin(600, 600, 0.005)
