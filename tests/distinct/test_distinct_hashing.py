"""Layout hashes: equal content, equal hash; any one change, another hash."""

from __future__ import annotations

import numpy as np
import pytest

from assure.distinct.hashing import layout_hashes, obstacle_hashes, pack_grids
from assure.world.sampling import sample_layouts


@pytest.mark.parametrize("size", [(16, 16), (5, 7), (9, 9), (33, 2)])
def test_every_single_cell_change_changes_the_hash(size: tuple[int, int]) -> None:
    batch = sample_layouts(size, 3, 1, seed=11)
    w, h = size
    grids = np.repeat(batch.blocked, w * h, axis=0)
    grids.reshape(w * h, -1)[np.arange(w * h), np.arange(w * h)] ^= True  # flip cell i
    base = obstacle_hashes(pack_grids(batch.blocked), size)
    flipped = obstacle_hashes(pack_grids(grids), size)
    assert len(set(flipped.tolist()) | {int(base[0])}) == w * h + 1


def test_obstacle_hash_ignores_ends_but_layout_hash_does_not() -> None:
    a = sample_layouts((8, 8), 5, 2, seed=2)
    same_obstacles = obstacle_hashes(pack_grids(a.blocked[[0, 0]]), (8, 8))
    assert same_obstacles[0] == same_obstacles[1]
    full = layout_hashes(same_obstacles, (8, 8), a.start[[0, 1]], a.goal[[0, 1]])
    assert full[0] != full[1]
    swapped = layout_hashes(same_obstacles[:1], (8, 8), a.goal[:1], a.start[:1])
    assert swapped[0] != full[0]


def test_size_is_part_of_the_hash() -> None:
    empty_a = np.zeros((1, 4, 6), dtype=bool)
    empty_b = np.zeros((1, 6, 4), dtype=bool)
    assert obstacle_hashes(pack_grids(empty_a), (4, 6)) != obstacle_hashes(
        pack_grids(empty_b), (6, 4))


def test_equal_batches_hash_equal_and_distinct_ones_do_not_collide() -> None:
    batch = sample_layouts((16, 16), 8, 20_000, seed=5)
    one = obstacle_hashes(pack_grids(batch.blocked), (16, 16))
    two = obstacle_hashes(pack_grids(batch.blocked.copy()), (16, 16))
    assert np.array_equal(one, two)
    distinct_grids = np.unique(batch.blocked.reshape(len(batch), -1), axis=0).shape[0]
    assert np.unique(one).size == distinct_grids
