"""The 8 symmetries: grids and cells agree, inverses undo, an asymmetric layout has 8 images."""

from __future__ import annotations

import numpy as np
import pytest

from assure.distinct.hashing import layout_hashes, obstacle_hashes, pack_grids
from assure.distinct.symmetry import (
    SYMMETRIES,
    cell_permutation,
    image_size,
    inverse,
    map_grids,
    map_points,
)


@pytest.mark.parametrize("name", SYMMETRIES)
def test_grid_view_matches_cell_mapping(name: str) -> None:
    rng = np.random.default_rng(3)
    grids = rng.random((4, 5, 7)) < 0.4  # not square: catches a swapped axis
    out = map_grids(name, grids)
    expected = np.zeros((4, *image_size(name, (5, 7))), dtype=bool)
    expected.reshape(4, -1)[:, cell_permutation(name, (5, 7))] = grids.reshape(4, -1)
    assert out.shape == expected.shape
    assert np.array_equal(out, expected)
    xs, ys = np.nonzero(grids[0])
    moved = map_points(name, np.stack([xs, ys], axis=1), (5, 7))
    assert out[0][moved[:, 0], moved[:, 1]].all()
    assert out[0].sum() == grids[0].sum()


@pytest.mark.parametrize("name", SYMMETRIES)
def test_inverse_undoes(name: str) -> None:
    grids = np.random.default_rng(4).random((2, 6, 3)) < 0.5
    back = map_grids(inverse(name), map_grids(name, grids))
    assert np.array_equal(back, grids)


def test_rot90_is_anticlockwise() -> None:
    # East of the centre goes north under an anticlockwise quarter turn.
    pts = map_points("rot90", np.array([[2, 1]]), (3, 3))
    assert pts.tolist() == [[1, 2]]


def test_asymmetric_layout_has_eight_distinct_images() -> None:
    grid = np.zeros((1, 4, 4), dtype=bool)
    grid[0, 0, 1] = grid[0, 2, 0] = True
    start, goal = np.array([[0, 0]]), np.array([[3, 1]])
    hashes = set()
    for name in SYMMETRIES:
        img = map_grids(name, grid)
        size = image_size(name, (4, 4))
        ohash = obstacle_hashes(pack_grids(img), size)
        full = layout_hashes(ohash, size, map_points(name, start, (4, 4)),
                             map_points(name, goal, (4, 4)))
        hashes.add(int(full[0]))
    assert len(hashes) == 8
