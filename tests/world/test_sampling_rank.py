"""The sampler's ranking: the stream's definition, argpartition at ranks k and k+1, exactly.

A training set is regenerated from its seeds, so a faster ranking must give every layout
the stream gave before, ties included.
"""

from __future__ import annotations

import numpy as np
import pytest

from assure.world.sampling import CHUNK, _by_rank, sample_layouts


def by_definition(keys: np.ndarray, k: int) -> tuple[np.ndarray, ...]:
    order = np.argpartition(keys, [k, k + 1], axis=1)
    blocked = np.zeros(keys.shape, dtype=bool)
    np.put_along_axis(blocked, order[:, :k], True, axis=1)
    return blocked, order[:, k], order[:, k + 1]


@pytest.mark.parametrize(("cells", "k"), [(1024, 256), (1024, 0), (1024, 1022), (4096, 512),
                                          (256, 64), (36, 1), (4, 2)])
def test_ranks_are_those_of_argpartition(cells: int, k: int) -> None:
    keys = np.random.default_rng(cells + k).random((300, cells))
    for got, want in zip(_by_rank(keys, k), by_definition(keys, k), strict=True):
        assert np.array_equal(got, want)


def test_rows_with_ties_are_ranked_by_argpartition_itself() -> None:
    keys = np.random.default_rng(2).random((300, 64))
    keys[:, 5] = keys[:, 9]  # a tie in every row, at or below rank k+1 in about a third
    keys[3] = 0.5  # every cell tied
    keys[7, :3] = keys[7, 3]
    for got, want in zip(_by_rank(keys, 20), by_definition(keys, 20), strict=True):
        assert np.array_equal(got, want)


def test_a_stream_still_draws_its_layouts() -> None:
    """The stream's first chunk, rebuilt from its generator the defining way."""
    batch = sample_layouts((32, 32), 256, CHUNK, seed=7)
    keys = np.random.default_rng(7).random((CHUNK, 32 * 32))
    blocked, goal, start = by_definition(keys, 256)
    assert np.array_equal(batch.blocked.reshape(CHUNK, -1), blocked)
    assert np.array_equal(batch.goal, np.stack(np.divmod(goal, 32), axis=1))
    assert np.array_equal(batch.start, np.stack(np.divmod(start, 32), axis=1))
