"""Skipping ahead in a layout stream lands where drawing would: workers start mid-stream."""

from __future__ import annotations

import numpy as np
import pytest

from assure.distinct.spec import read_training_spec
from assure.distinct.trainset import spec_blocks, spec_ranges
from assure.world.sampling import CHUNK, LayoutStream, SamplerSpec


def _same(a, b) -> bool:
    return (np.array_equal(a.blocked, b.blocked) and np.array_equal(a.start, b.start)
            and np.array_equal(a.goal, b.goal) and a.labels == b.labels)


@pytest.mark.parametrize(("taken", "skipped"), [
    (0, 3 * CHUNK), (100, 2 * CHUNK + 50), (0, 17), (CHUNK, CHUNK), (5, 0)])
@pytest.mark.parametrize(("size", "k"), [((16, 16), 4), ((7, 5), 3)])
def test_skip_lands_where_take_would(taken, skipped, size, k) -> None:
    whole = LayoutStream(SamplerSpec(size, k, 11)).take(taken + skipped + 600)
    stream = LayoutStream(SamplerSpec(size, k, 11))
    if taken:
        stream.take(taken)
    stream.skip(skipped)
    lo = taken + skipped
    assert _same(stream.take(600), whole.subset(slice(lo, lo + 600)))
    assert stream.n_drawn == lo + 600


def test_family_stream_skips_too() -> None:
    spec = read_training_spec({"sampler": "assure.world.sampling.LayoutStream",
                               "chunk": CHUNK, "lessons": [{
                                   "lesson": 0, "size": [16, 16], "n_obstacles": 8,
                                   "seed": 5, "n_layouts": 300,
                                   "generator": "assure.scenarios.stream.FamilyStream",
                                   "recipes": [{"family": "corridor", "params": {}}]}]})
    whole = spec.lessons[0].stream().take(300)
    stream = spec.lessons[0].stream()
    stream.skip(130)
    assert _same(stream.take(170), whole.subset(slice(130, 300)))


def test_ranges_cover_the_whole_pass_block_for_block() -> None:
    spec = read_training_spec({"sampler": "assure.world.sampling.LayoutStream",
                               "chunk": CHUNK, "lessons": [
                                   {"lesson": 0, "size": [8, 8], "n_obstacles": 3,
                                    "seed": 1, "n_layouts": 1000},
                                   {"lesson": 1, "size": [9, 9], "n_obstacles": 5,
                                    "seed": 2, "n_layouts": 777}]})
    whole = list(spec_blocks(spec, limit=1500, block=128))
    ranges = spec_ranges(spec, 1500, 128, 3)
    assert len(ranges) == 3 + 2  # 8 blocks of lesson 0, 4 (500 layouts) of lesson 1
    split = [b for r in reversed(ranges) for b in spec_blocks(spec, 1500, 128, [r])]
    assert len(split) == len(whole)
    for a, b in zip(whole, sorted(split, key=lambda b: b.offset), strict=True):
        assert (a.offset, a.lesson) == (b.offset, b.lesson) and _same(a.batch, b.batch)
