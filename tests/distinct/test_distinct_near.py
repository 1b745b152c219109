"""The near-duplicate index against its definition: every pair with both ends in the radius
and a Jaccard similarity at or above the threshold (obstacles not identical), none other."""

from __future__ import annotations

import numpy as np
import pytest

from assure.distinct import DistinctThresholds
from assure.distinct import near as near_mod
from assure.distinct.near import MAX_RADIUS, NearIndex
from assure.distinct.symmetry import SYMMETRIES, map_grids, map_points
from assure.distinct.variants import TestSet
from assure.errors import InputError
from assure.world.batch import LayoutBatch


def pairs_by_definition(train: LayoutBatch, test: LayoutBatch, jaccard: float, radius: int
                        ) -> dict[tuple[int, int], float]:
    """(training row, test layout) -> best Jaccard over the test layout's images, pair by pair."""
    out: dict[tuple[int, int], float] = {}
    for name in SYMMETRIES:
        grids = map_grids(name, test.blocked)
        if grids.shape[1:] != train.blocked.shape[1:]:
            continue
        starts = map_points(name, test.start, test.size)
        goals = map_points(name, test.goal, test.size)
        for r in range(len(train)):
            a = train.blocked[r]
            for t in range(len(test)):
                inter, union = int((a & grids[t]).sum()), int((a | grids[t]).sum())
                ends = max(np.abs(train.start[r] - starts[t]).max(),
                           np.abs(train.goal[r] - goals[t]).max())
                if grids[t].any() and ends <= radius and inter < union \
                        and inter / union >= jaccard:
                    out[(r, t)] = max(out.get((r, t), 0.0), inter / union)
    return out


def near_copies(rng: np.random.Generator, n: int, size: tuple[int, int]) -> LayoutBatch:
    """Random test grids (their near copies: ``moved``)."""
    blocked = rng.random((n, *size)) < 0.25
    start = rng.integers(0, size, (n, 2))
    goal = rng.integers(0, size, (n, 2))
    return LayoutBatch(blocked, start, goal, tuple(f"t{i}" for i in range(n)))


def moved(rng: np.random.Generator, test: LayoutBatch, copies: int) -> LayoutBatch:
    """Copies of each test grid with up to two cells flipped and their ends moved by up to
    4 cells: pairs at every distance around the radius."""
    rows = np.repeat(np.arange(len(test)), copies)
    blocked = test.blocked[rows].copy()
    for grid in blocked:
        for _ in range(rng.integers(0, 3)):
            grid.flat[rng.integers(grid.size)] ^= True
    size = np.array(test.size)

    def shift() -> np.ndarray:  # half the coordinates kept, the rest moved by up to 4
        return rng.integers(-4, 5, (rows.size, 2)) * (rng.random((rows.size, 2)) < 0.5)

    start = np.clip(test.start[rows] + shift(), 0, size - 1)
    goal = np.clip(test.goal[rows] + shift(), 0, size - 1)
    return LayoutBatch(blocked, start, goal, tuple(f"c{i}" for i in range(rows.size)))


@pytest.mark.parametrize("dense", [True, False])
@pytest.mark.parametrize("radius", [0, 1, 2, MAX_RADIUS])
@pytest.mark.parametrize("size", [(8, 8), (9, 6)])
def test_pairs_are_those_of_the_definition(radius: int, size: tuple[int, int], dense: bool,
                                           monkeypatch) -> None:
    """With the table of keys in use (grids up to 64x64) and without it (larger ones)."""
    if not dense:
        monkeypatch.setattr(near_mod, "DENSE_KEYS", 0)
    rng = np.random.default_rng(radius + 10 * size[1])
    test = near_copies(rng, 12, size)
    train = moved(rng, test, 25)
    want = pairs_by_definition(train, test, 0.8, radius)
    index = NearIndex(TestSet.of(test), 0.8, radius)
    assert all((i.used is not None) == dense for i in index._by_size.values())
    got = index.query(train.blocked, train.start, train.goal)
    found = dict(zip(zip(got.row.tolist(), got.owner.tolist(), strict=True),
                     got.jaccard.tolist(), strict=True))
    assert found == pytest.approx(want)
    assert len(want) > 10  # the case above happens: pairs in the radius, and out of it
    assert len(got.row) == len(found)  # one pair per (training row, test layout)


def test_many_images_sharing_their_ends_are_compared_in_pieces(monkeypatch) -> None:
    """Pieces of the candidate expansion (bounded for memory) give the same pairs."""
    rng = np.random.default_rng(4)
    base = near_copies(rng, 1, (10, 10))
    test = moved(rng, base, 40)  # forty test layouts around one start and goal
    train = moved(rng, base, 30)
    index = NearIndex(TestSet.of(test), 0.8, 1)
    whole = index.query(train.blocked, train.start, train.goal)
    monkeypatch.setattr(near_mod, "_MAX_PAIRS", 7)
    pieces = index.query(train.blocked, train.start, train.goal)
    assert whole.row.size > 50
    for a, b in zip((whole.row, whole.owner, whole.sym, whole.jaccard),
                    (pieces.row, pieces.owner, pieces.sym, pieces.jaccard), strict=True):
        assert np.array_equal(a, b)


def test_a_radius_beyond_the_index_is_refused() -> None:
    with pytest.raises(InputError, match="near_radius"):
        DistinctThresholds(near_radius=MAX_RADIUS + 1)
    with pytest.raises(InputError, match="near_radius"):
        DistinctThresholds(near_radius=-1)
