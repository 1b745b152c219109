"""Features and their KS table; thresholds refuse bad values."""

from __future__ import annotations

import numpy as np
import pytest

from assure.distinct import DistinctOptions, DistinctThresholds, check_distinct
from assure.distinct.features import compare, layout_features, sample_rows
from assure.errors import InputError
from assure.world.batch import LayoutBatch
from assure.world.layout import Layout
from assure.world.sampling import sample_layouts


def test_features_of_a_walled_layout() -> None:
    # A wall at x = 2 from y = 0 to 3 on a 5x5 grid: the path from (0,0) to (4,0) goes round.
    wall = Layout.create([5, 5], [[2, y] for y in range(4)], [0, 0], [4, 0])
    boxed = Layout.create([5, 5], [[0, 1], [1, 0]], [0, 0], [4, 4])
    f = layout_features(LayoutBatch.from_layouts([wall, boxed]))
    assert f["density"].tolist() == [4 / 25, 2 / 25]
    assert f["path_length"][0] == 12 and np.isnan(f["path_length"][1])
    assert f["detour_ratio"][0] == pytest.approx(12 / 4)


def test_same_distribution_small_statistic_other_large() -> None:
    a = layout_features(sample_layouts((16, 16), 16, 800, 1))
    b = layout_features(sample_layouts((16, 16), 16, 800, 2))
    c = layout_features(sample_layouts((16, 16), 48, 800, 3))
    same = {r.feature: r for r in compare(a, b)}
    other = {r.feature: r for r in compare(a, c)}
    assert same["path_length"].ks_statistic < 0.1 and same["path_length"].p_value > 0.01
    assert other["detour_ratio"].ks_statistic > same["detour_ratio"].ks_statistic
    assert other["density"].ks_statistic == pytest.approx(1.0)


def test_sample_rows_is_even_and_complete_when_small() -> None:
    assert sample_rows(5, 10).tolist() == [0, 1, 2, 3, 4]
    rows = sample_rows(1_000_000, 100)
    assert rows.size == 100 and rows[0] == 0 and rows[-1] == 999_999
    assert np.ptp(np.diff(rows)) <= 1


@pytest.mark.parametrize(
    "data",
    [{"max_exact_fraction": 1.5}, {"near_jaccard": 0}, {"near_radius": -1},
     {"near_radius": 1.5}, {"max_near_fraction": "low"}, {"max_exakt_fraction": 0}],
)
def test_bad_thresholds_are_refused(data: dict) -> None:
    with pytest.raises(InputError) as err:
        DistinctThresholds.from_dict(data, "requirements.yaml: thresholds")
    assert "requirements.yaml: thresholds" in str(err.value) or "threshold" in str(err.value)


def test_thresholds_round_trip() -> None:
    thr = DistinctThresholds(max_near_fraction=None, near_jaccard=0.9)
    assert DistinctThresholds.from_dict(thr.to_dict()) == thr


def test_scenario_features_join_the_table() -> None:
    train = sample_layouts((12, 12), 20, 60, 1).layouts()
    test = sample_layouts((12, 12), 20, 30, 2).layouts()
    opts = DistinctOptions(scenario_features=True, n_feature_samples=40, near=False)
    rows = {r.feature: r for r in check_distinct(train, test, options=opts).features}
    assert {"density", "chokepoints", "greedy_run", "corridor_cells"} <= set(rows)
    assert rows["greedy_run"].n_train == 40 and rows["greedy_run"].n_test == 30
    assert rows["chokepoints"].ks_statistic is not None
