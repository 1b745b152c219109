"""Bulk seeding gives numpy's own SeedSequence words, PCG64 states and draws."""

from __future__ import annotations

import numpy as np
import pytest

from assure.scenarios.generate import layout_seed
from assure.scenarios.seeds import layout_seeds, seed_words, seeded


@pytest.mark.parametrize("m", [1, 2, 3, 4, 5, 9])
def test_words_are_those_of_seed_sequence(m: int) -> None:
    entropy = np.random.default_rng(m).integers(0, 2**32, (200, m), dtype=np.uint64)
    entropy[:3], entropy[3:6] = 0, 2**32 - 1  # the extremes of one entropy word
    want = np.stack([np.random.SeedSequence([int(x) for x in row]).generate_state(8)
                     for row in entropy])
    assert np.array_equal(seed_words(entropy, 8), want)


def test_layout_seeds_are_layout_seed_row_by_row() -> None:
    js = np.array([0, 1, 7777, 2**31, 2**32 - 1])
    got = layout_seeds(12345, js, 3)
    assert got.tolist() == [layout_seed(12345, int(j), 3) for j in js]
    wide = layout_seeds(2**40 + 3, js[:2])  # a part of several words: the scalar definition
    assert wide.tolist() == [layout_seed(2**40 + 3, int(j)) for j in js[:2]]


def test_seeded_generators_draw_as_default_rng() -> None:
    seeds = np.random.default_rng(5).integers(0, 2**32, 300)
    seeds[:2] = [0, 2**32 - 1]
    free = np.arange(700)
    for seed, gen in zip(seeds.tolist(), seeded(seeds), strict=True):
        ref = np.random.default_rng(seed)
        assert gen.bit_generator.state == ref.bit_generator.state
        assert np.array_equal(gen.choice(free, size=96, replace=False),
                              ref.choice(free, size=96, replace=False))


def test_a_seed_wider_than_32_bits_is_refused() -> None:
    with pytest.raises(ValueError, match="32-bit"):
        next(seeded(np.array([2**32])))
