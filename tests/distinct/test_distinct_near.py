"""Band keys of the near-duplicate index: the definition, band by band, for any batch."""

from __future__ import annotations

import numpy as np
import pytest

from assure.distinct.hashing import mix64
from assure.distinct.near import N_BANDS, N_ROWS, _table, band_keys
from assure.world.sampling import sample_layouts


def keys_by_definition(blocked: np.ndarray, table: np.ndarray) -> np.ndarray:
    """One grid and one band at a time: band b folds min-hashes b*N_ROWS.. into a key seeded b."""
    out = np.empty((len(blocked), N_BANDS), dtype=np.uint64)
    for i, grid in enumerate(blocked):
        cells = np.flatnonzero(grid)
        sig = (table[cells].min(axis=0) if cells.size
               else np.full(table.shape[1], np.iinfo(np.uint64).max, dtype=np.uint64))
        for b in range(N_BANDS):
            acc = np.array([b], dtype=np.uint64)
            for j in range(b * N_ROWS, (b + 1) * N_ROWS):
                acc = mix64(acc ^ sig[j])
            out[i, b] = acc[0]
    return out


@pytest.mark.parametrize(("size", "k"), [((32, 32), 256), ((16, 16), 24), ((9, 7), 1)])
def test_band_keys_follow_the_definition_for_random_layouts(size: tuple[int, int], k: int) -> None:
    blocked = sample_layouts(size, k, 300, seed=5).blocked
    table = _table(size)
    assert np.array_equal(band_keys(blocked, table), keys_by_definition(blocked, table))


def test_band_keys_follow_the_definition_for_ragged_and_empty_grids() -> None:
    rng = np.random.default_rng(3)
    blocked = rng.random((200, 16, 16)) < rng.random((200, 1, 1)) * 0.4  # counts differ
    blocked[:5] = False  # no obstacles: the all-max signature
    table = _table((16, 16))
    assert np.array_equal(band_keys(blocked, table), keys_by_definition(blocked, table))


def test_one_obstacle_moved_changes_the_keys() -> None:
    blocked = sample_layouts((16, 16), 40, 1, seed=9).blocked.copy()
    table = _table((16, 16))
    before = band_keys(blocked, table)
    cell = np.flatnonzero(~blocked[0])[0]
    blocked[0].flat[np.flatnonzero(blocked[0])[0]] = False
    blocked[0].flat[cell] = True
    assert (band_keys(blocked, table) != before).any()
