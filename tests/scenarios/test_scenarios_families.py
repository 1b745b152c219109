"""Every family yields valid, tagged, reproducible layouts with the structure it claims."""

from __future__ import annotations

import networkx as nx
import numpy as np
import pytest

from assure.scenarios import FAMILIES, ParamError, layout_features
from assure.scenarios.features import free_graph
from assure.world.geometry import is_solvable
from assure.world.layout import Layout


def solvable(lay: Layout) -> bool:
    return bool(
        is_solvable(lay.blocked_grid()[None], np.array([lay.start]), np.array([lay.goal]))[0]
    )


def line_cells(a: tuple[int, int], b: tuple[int, int]) -> set[tuple[int, int]]:
    """Cells the straight segment between two cell centres passes through (dense sampling)."""
    n = 8 * (abs(b[0] - a[0]) + abs(b[1] - a[1])) + 1
    ts = np.linspace(0.0, 1.0, n)
    xs = np.rint(a[0] + ts * (b[0] - a[0])).astype(int)
    ys = np.rint(a[1] + ts * (b[1] - a[1])).astype(int)
    return set(zip(xs.tolist(), ys.tolist(), strict=True))


def as_columns(lay: Layout) -> tuple[np.ndarray, tuple[int, int], tuple[int, int]]:
    """Grid, start, goal turned so that a full-height band of obstacles runs along y."""
    grid = lay.blocked_grid()
    if grid.any(axis=0).sum() < grid.any(axis=1).sum():  # fewer occupied rows: a row band
        return grid.T, lay.start[::-1], lay.goal[::-1]
    return grid, lay.start, lay.goal


def free_neighbours(grid: np.ndarray, x: int, y: int) -> int:
    w, h = grid.shape
    cells = ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1))
    return sum(0 <= cx < w and 0 <= cy < h and not grid[cx, cy] for cx, cy in cells)


SIZES = [(16, 16), (32, 32), (20, 14)]


@pytest.mark.parametrize("name", list(FAMILIES))
@pytest.mark.parametrize("size", SIZES)
def test_family_layouts_are_valid_tagged_and_keep_the_solvability_promise(name, size):
    fam = FAMILIES[name]
    for seed in range(4):
        lay = fam.generate(size, None, seed, ident=f"{name}-{seed}")
        assert lay.size == size and lay.tags[0] == name and lay.seed == seed
        assert solvable(lay) == fam.solvable
        tagged = set(fam.defaults) - set(fam.untagged)
        assert all(f"{k}=" in " ".join(lay.tags) for k in tagged)


@pytest.mark.parametrize("name", list(FAMILIES))
@pytest.mark.parametrize("size", SIZES)
def test_generate_grid_is_the_generated_layout_as_a_grid(name, size):
    """A training stream builds grids without Layouts: the same cells, start and goal."""
    fam = FAMILIES[name]
    for seed in range(6):
        lay = fam.generate(size, None, seed)
        grid, start, goal = fam.generate_grid(size, None, seed)
        assert np.array_equal(grid, lay.blocked_grid())
        assert (start, goal) == (lay.start, lay.goal)


@pytest.mark.parametrize("name", list(FAMILIES))
def test_same_seed_same_layout_other_seed_other_layout(name):
    fam = FAMILIES[name]
    a, b = fam.generate((16, 16), None, 7), fam.generate((16, 16), None, 7)
    others = {fam.generate((16, 16), None, s).content_hash for s in range(8, 12)}
    assert a == b
    assert len(others | {a.content_hash}) > 1


@pytest.mark.parametrize("params", [
    {}, {"shape": "C", "width": 5}, {"variant": "nested", "width": 5, "depth": 6},
    {"variant": "double", "depth": 3},
])
def test_cul_de_sac_blocks_the_line_and_catches_the_greedy_walk(params):
    fam = FAMILIES["cul-de-sac"]
    for seed in range(6):
        lay = fam.generate((16, 16), params, seed)
        feats = layout_features([lay])[0]
        assert line_cells(lay.start, lay.goal) & set(lay.obstacles), "line not blocked"
        assert not feats.greedy_reaches_goal and feats.greedy_run > 0
        # The greedy walk went in through the mouth (towards the goal) and is trapped:
        # from its dead end the way out is longer than the straight distance.
        assert feats.optimal_length > feats.manhattan


def test_cul_de_sac_canonical_mouth_faces_the_start():
    fam = FAMILIES["cul-de-sac"]
    p = fam.resolve({"depth": 5, "width": 3})
    draft = fam.build((16, 16), p, np.random.default_rng(0))
    xs = [x for x, _ in draft.obstacles]
    back = max(xs)
    mouth_row = [(x, draft.start[1]) in draft.obstacles for x in range(min(xs), back)]
    assert draft.start[0] < min(xs) < back < draft.goal[0]
    assert not any(mouth_row)  # open from the mouth to the back wall on the start's row
    assert (back, draft.start[1]) in draft.obstacles


@pytest.mark.parametrize("variant", ["single", "nested", "double"])
def test_cul_de_sac_inside_start_faces_the_back_wall_with_the_goal_behind(variant):
    fam = FAMILIES["cul-de-sac"]
    p = fam.resolve({"depth": 6, "width": 5, "variant": variant, "start": "inside"})
    outside = fam.build((24, 16), {**p, "start": "outside"}, np.random.default_rng(4))
    draft = fam.build((24, 16), p, np.random.default_rng(4))
    assert draft.obstacles == outside.obstacles and draft.goal == outside.goal
    east = (draft.start[0] + 1, draft.start[1])
    assert east in draft.obstacles and draft.start not in draft.obstacles
    assert draft.start[0] < draft.goal[0]
    lay = fam.generate((24, 16), p, 9)
    assert solvable(lay) and "start=inside" in lay.tags


def test_cul_de_sac_default_start_is_not_tagged():
    lay = FAMILIES["cul-de-sac"].generate((16, 16), {"depth": 4}, 0)
    assert not any(t.startswith("start=") for t in lay.tags)


@pytest.mark.parametrize("shape", ["straight", "zigzag", "detour"])
def test_corridor_passages_are_one_cell_wide(shape):
    fam = FAMILIES["corridor"]
    for seed in range(6):
        lay = fam.generate((16, 16), {"shape": shape}, seed)
        grid, start, goal = as_columns(lay)
        band = np.flatnonzero(grid.any(axis=1))
        assert (np.diff(band) == 1).all()  # one solid band of adjacent columns
        passage = [(x, y) for x in band for y in range(grid.shape[1]) if not grid[x, y]]
        assert passage and all(free_neighbours(grid, x, y) <= 2 for x, y in passage)
        west, east = sorted((start[0], goal[0]))
        assert west < band.min() and east > band.max()  # the band lies between them


@pytest.mark.parametrize("params", [{}, {"offset": 6, "gap": 2}, {"thickness": 2}])
def test_wall_gap_has_one_gap_away_from_the_straight_line(params):
    fam = FAMILIES["wall-gap"]
    p = fam.resolve(params)
    for seed in range(6):
        lay = fam.generate((16, 16), params, seed)
        grid, start, goal = as_columns(lay)
        wall = np.flatnonzero(grid.any(axis=1))
        assert len(wall) == p["thickness"]
        gap_rows = np.flatnonzero(~grid[wall].any(axis=0))
        assert len(gap_rows) == p["gap"] and np.ptp(gap_rows) == p["gap"] - 1
        for row in (start[1], goal[1]):
            assert np.abs(gap_rows - row).min() >= p["offset"]


def test_dense_clutter_meets_the_density_and_refuses_what_cannot_be_met():
    fam = FAMILIES["dense-clutter"]
    lay = fam.generate((16, 16), {"density": 0.35}, 1)
    assert abs(len(lay.obstacles) - 0.35 * 256) <= 1
    with pytest.raises(ParamError, match="density"):
        fam.generate((16, 16), {"density": 1.5}, 1)
    with pytest.raises(ParamError, match="no solvable dense-clutter layout"):
        fam.generate((16, 16), {"density": 0.95, "min_distance": 10}, 1)


def test_maze_without_loops_is_a_tree_and_loops_add_cycles():
    fam = FAMILIES["maze"]
    for loops, is_tree in ((0, True), (8, False)):
        lay = fam.generate((15, 15), {"loops": loops}, 3)
        g = free_graph(lay.blocked_grid())
        assert nx.is_connected(g)
        assert nx.is_tree(g) == is_tree


def test_spiral_goal_in_the_centre_behind_every_ring():
    fam = FAMILIES["spiral"]
    for rings in (1, 3):
        lay = fam.generate((16, 16), {"rings": rings}, 2)
        feats = layout_features([lay])[0]
        grid = lay.blocked_grid()
        gx, gy = lay.goal
        assert free_neighbours(grid, gx, gy) == 1  # the innermost cell
        assert feats.bottlenecks >= rings  # every ring's gap is on every path


@pytest.mark.parametrize("inside", ["goal", "start"])
@pytest.mark.parametrize("facing", ["away", "side", "toward"])
def test_pocket_endpoint_sits_in_a_room_with_one_narrow_entrance(inside, facing):
    fam = FAMILIES["pocket"]
    lay = fam.generate((16, 16), {"inside": inside, "facing": facing, "interior": 3}, 5)
    feats = layout_features([lay])[0]
    assert feats.bottlenecks >= 1
    cell = lay.goal if inside == "goal" else lay.start
    g = free_graph(lay.blocked_grid())
    cuts = set(nx.articulation_points(g))
    # Blocking the cut cell next to the room leaves the endpoint in the 3x3 room alone.
    doors = [c for c in cuts if abs(c[0] - cell[0]) <= 3 and abs(c[1] - cell[1]) <= 3]
    assert doors
    sizes = []
    for door in doors:
        h = g.copy()
        h.remove_node(door)
        sizes.append(len(nx.node_connected_component(h, cell)))
    assert 9 in sizes


@pytest.mark.parametrize("how", ["room", "wall"])
@pytest.mark.parametrize("sealed", ["goal", "start"])
def test_unsolvable_is_unsolvable(how, sealed):
    fam = FAMILIES["unsolvable"]
    for seed in range(4):
        assert not solvable(fam.generate((16, 16), {"how": how, "sealed": sealed}, seed))


@pytest.mark.parametrize(("name", "params", "key"), [
    ("cul-de-sac", {"depth": 40}, "depth"),
    ("cul-de-sac", {"width": 20}, "width"),
    ("cul-de-sac", {"shape": "O"}, "shape"),
    ("cul-de-sac", {"depth": "deep"}, "depth"),
    ("cul-de-sac", {"colour": 1}, "colour"),
    ("corridor", {"turns": 9}, "turns"),
    ("spiral", {"rings": 5}, "rings"),
    ("pocket", {"interior": 14}, "interior"),
    ("pocket", {"entrance": 4}, "entrance"),
    ("open-field", {"density": 0.5}, "density"),
    ("wall-gap", {"offset": 15}, "offset"),
])
def test_impossible_or_unknown_parameters_are_refused_naming_the_key(name, params, key):
    with pytest.raises(ParamError) as info:
        FAMILIES[name].generate((16, 16), params, 0)
    assert info.value.key == key and str(info.value).startswith(f"params.{key}:")
    assert "\n" not in str(info.value)
