"""Band keys of the near-duplicate index: the definition, band by band, for any batch."""

from __future__ import annotations

import numpy as np
import pytest

from assure.distinct.hashing import mix64
from assure.distinct.near import N_BANDS, N_ROWS, NearIndex, _candidates, _table, band_keys
from assure.distinct.variants import TestSet
from assure.world.batch import LayoutBatch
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


def test_candidates_are_every_test_set_sharing_a_band_key() -> None:
    """Test sets one cell apart share most band keys: a training grid sharing a key must be
    paired with every one of them, not only the first in sorted order."""
    base = sample_layouts((16, 16), 40, 1, seed=2)
    free, cells = np.flatnonzero(~base.blocked[0]), np.flatnonzero(base.blocked[0])
    grids = np.repeat(base.blocked, 12, axis=0)
    for i in range(1, 12):  # each test grid moves another obstacle to another free cell
        grids[i].flat[cells[i]] = False
        grids[i].flat[free[i]] = True
    starts, goals = np.repeat(base.start, 12, axis=0), np.repeat(base.goal, 12, axis=0)
    index = NearIndex(TestSet.of(LayoutBatch(grids, starts, goals,
                                             tuple(f"t{i}" for i in range(12)))), 0.8, 1)
    idx = index._by_size[(16, 16)]
    train = np.concatenate([base.blocked, grids[1:4]])
    keys = band_keys(train, _table((16, 16)))
    shared = 0
    for band in range(N_BANDS):
        got = {(int(r), int(u)) for rows, us in _candidates(idx, band, keys[:, band])
               for r, u in zip(rows, us, strict=True)}
        want = {(r, int(idx.order[band][p])) for r in range(len(train))
                for p in np.flatnonzero(idx.keys[band] == keys[r, band])}
        assert got == want
        shared += sum(1 for r in range(len(train)) if (idx.keys[band] == keys[r, band]).sum() > 1)
    assert shared > 0  # the case above happens: a key shared by several test sets
