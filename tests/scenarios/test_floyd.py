"""assure.scenarios.floyd: the sets numpy's choice(replace=False) picks, for many rows at once."""

from __future__ import annotations

import numpy as np
import pytest

from assure.scenarios.floyd import MAX_POPULATION, chosen_sets, words_needed
from assure.scenarios.seeds import seeded
from assure.scenarios.stream import FreeCells


def _numpy_set(seed: int, pop: int, k: int) -> list[int]:
    return sorted(np.random.default_rng(seed).choice(pop, size=k, replace=False).tolist())


def test_the_sets_are_numpys_for_many_sizes_and_seeds():
    rng = np.random.default_rng(5)
    pops = rng.integers(2, 4097, 400)
    for k in (1, 7, 24, 96, 200):
        rows = np.flatnonzero(pops > k)
        seeds = rng.integers(0, 2**32, len(rows))
        raw = np.stack([np.random.default_rng(int(s)).bit_generator.random_raw(words_needed(k))
                        for s in seeds])
        mask, ok = chosen_sets(raw, pops[rows], k)
        assert ok.mean() > 0.98  # a rejection is a chance of about k * n / 2**32 a row
        for r, (seed, pop) in enumerate(zip(seeds, pops[rows], strict=True)):
            if ok[r]:
                assert np.flatnonzero(mask[r]).tolist() == _numpy_set(int(seed), int(pop), k)


def test_a_word_numpy_would_draw_again_is_marked():
    # Lemire's method redraws where (word * span) mod 2**32 < (2**32 - span) mod span;
    # word 0 gives 0 there, below that bound for any span that is not a power of two.
    raw = np.zeros((1, words_needed(3)), dtype=np.uint64)
    _, ok = chosen_sets(raw, np.array([100]), 3)
    assert ok.tolist() == [False]
    raw[:] = np.uint64(0x7FFFFFFF7FFFFFFF)  # words of 2**31 - 1: far from the sliver
    assert chosen_sets(raw, np.array([100]), 3)[1].tolist() == [True]


def test_populations_outside_the_algorithm_are_refused():
    raw = np.zeros((1, 2), dtype=np.uint64)
    with pytest.raises(ValueError):
        chosen_sets(raw, np.array([3]), 3)
    with pytest.raises(ValueError):
        chosen_sets(raw, np.array([MAX_POPULATION + 1]), 3)


def test_a_scatter_is_the_choice_of_each_grids_seeded_generator():
    rng = np.random.default_rng(9)
    bare = rng.random((60, 16, 16)) < 0.3
    bare[:5] = True  # grids with fewer free cells than the clutter
    bare[:5, 0, :3] = False
    start = np.zeros((60, 2), dtype=np.int64)
    goal = np.tile([[15, 15]], (60, 1))
    bare[:, 0, 0] = bare[:, 15, 15] = False
    free = FreeCells(bare, start, goal)
    seeds = rng.integers(0, 2**32, 60)
    got = free.scatter(np.arange(60), seeds, 40)
    for i, gen in enumerate(seeded(seeds)):
        cells = free.of(i)
        want = bare[i].ravel().copy()
        want[gen.choice(cells, size=min(40, cells.size), replace=False)] = True
        assert got[i].ravel().tolist() == want.tolist()
