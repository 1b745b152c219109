"""Scenario features, computed per layout: what situation a layout puts the drone in.

Optimal lengths come from the batched wavefront (``assure.world.geometry``); chokepoints
are articulation points of the free-cell graph (networkx); the rest is small numpy.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from typing import Any

import networkx as nx
import numpy as np
from scipy import ndimage

from assure.world.actions import MOVES
from assure.world.batch import group_by_size
from assure.world.geometry import UNREACHABLE, distance_fields
from assure.world.layout import Layout

OCTANTS = ("E", "NE", "N", "NW", "W", "SW", "S", "SE")
"""Goal directions from the start, counter-clockwise from east (y grows north)."""
UNTAGGED = "untagged"
"""Family of a layout whose first tag names no family."""

Cell = tuple[int, int]


@dataclass(frozen=True)
class Features:
    """What situation one layout holds."""

    family: str
    """The first tag when it names a registered family, else ``untagged``."""
    grid_size: int
    """The larger side of the grid, in cells."""
    n_obstacles: int
    """Obstacle cells."""
    density: float
    """Obstacle cells over all cells."""
    manhattan: int
    """Start-goal Manhattan distance."""
    optimal_length: int
    """Shortest path length, -1 where the goal cannot be reached."""
    solvable: bool
    """Whether the goal can be reached."""
    detour_ratio: float
    """Optimal length over Manhattan distance (NaN when unsolvable)."""
    greedy_run: int
    """Steps the greedy line (always closer to the goal) runs before a dead end or the goal."""
    greedy_reaches_goal: bool
    """Whether the greedy line reaches the goal without a dead end."""
    chokepoints: int
    """Articulation points of the free cells connected to the start."""
    bottlenecks: int
    """Cells on every start-goal path (chokepoints separating them), endpoints excluded."""
    corridor_cells: int
    """Free cells blocked on both sides along one axis (one cell wide), edges counting."""
    goal_octant: str
    """Direction of the goal from the start: E, NE, N, NW, W, SW, S or SE."""

    def to_dict(self) -> dict[str, Any]:
        out = asdict(self)
        if math.isnan(out["detour_ratio"]):
            out["detour_ratio"] = None
        return out


FEATURE_NAMES = tuple(Features.__dataclass_fields__)
"""Every feature a coverage bin may use."""


def layout_features(layouts: Sequence[Layout]) -> list[Features]:
    """Features of every layout, in order (shortest paths batched by grid size)."""
    optimal = np.zeros(len(layouts), dtype=np.int64)
    for idx, batch in group_by_size(layouts):
        dist = distance_fields(batch.blocked, batch.goal)
        rows = np.arange(len(batch))
        optimal[idx] = dist[rows, batch.start[:, 0], batch.start[:, 1]]
    return [_one(lay, int(opt)) for lay, opt in zip(layouts, optimal, strict=True)]


def _one(layout: Layout, optimal: int) -> Features:
    from assure.scenarios.registry import FAMILIES  # late: the registry imports families

    grid = layout.blocked_grid()
    w, h = layout.size
    manhattan = abs(layout.goal[0] - layout.start[0]) + abs(layout.goal[1] - layout.start[1])
    solvable = optimal != UNREACHABLE
    run, reached = greedy_run(grid, layout.start, layout.goal)
    choke, bottle = chokepoints(grid, layout.start, layout.goal)
    family = layout.tags[0] if layout.tags and layout.tags[0] in FAMILIES else UNTAGGED
    return Features(
        family=family,
        grid_size=max(w, h),
        n_obstacles=len(layout.obstacles),
        density=len(layout.obstacles) / (w * h),
        manhattan=manhattan,
        optimal_length=optimal,
        solvable=solvable,
        detour_ratio=optimal / manhattan if solvable else math.nan,
        greedy_run=run,
        greedy_reaches_goal=reached,
        chokepoints=choke,
        bottlenecks=bottle,
        corridor_cells=corridor_cells(grid),
        goal_octant=goal_octant(layout.start, layout.goal),
    )


def goal_octant(start: Cell, goal: Cell) -> str:
    """The octant (of 8, 45 degrees each, centred on the compass points) holding the goal."""
    angle = math.atan2(goal[1] - start[1], goal[0] - start[0])
    return OCTANTS[round(angle / (math.pi / 4)) % 8]


def greedy_run(grid: np.ndarray, start: Cell, goal: Cell) -> tuple[int, bool]:
    """Steps of the greedy line: each step to the free neighbour nearest the goal among
    those that close the Manhattan distance (nearest by Euclidean distance, then N, E, S, W
    order); it ends at the goal or where every such neighbour is blocked or off the grid."""
    w, h = grid.shape
    pos, steps = np.array(start), 0
    target = np.array(goal)
    while not (pos == target).all():
        delta = target - pos
        closer = [a for a in range(4) if int(np.dot(MOVES[a], delta)) > 0]
        closer.sort(key=lambda a: float(np.hypot(*(delta - MOVES[a]))))
        for a in closer:
            x, y = pos + MOVES[a]
            if 0 <= x < w and 0 <= y < h and not grid[x, y]:
                pos = np.array((x, y))
                steps += 1
                break
        else:
            return steps, False
    return steps, True


def corridor_cells(grid: np.ndarray) -> int:
    """Free cells blocked (or at the edge) both north and south, or both east and west."""
    padded = np.pad(grid, 1, constant_values=True)
    north, south = padded[1:-1, 2:], padded[1:-1, :-2]
    east, west = padded[2:, 1:-1], padded[:-2, 1:-1]
    return int((~grid & ((north & south) | (east & west))).sum())


def free_graph(grid: np.ndarray) -> nx.Graph:
    """The 4-connected graph of free cells (nodes are (x, y) tuples)."""
    free = ~grid
    g = nx.Graph()
    g.add_nodes_from(map(tuple, np.argwhere(free).tolist()))
    for dx, dy in ((1, 0), (0, 1)):
        both = free[: free.shape[0] - dx, : free.shape[1] - dy] & free[dx:, dy:]
        xs, ys = np.nonzero(both)
        g.add_edges_from(
            ((x, y), (x + dx, y + dy)) for x, y in zip(xs.tolist(), ys.tolist(), strict=True)
        )
    return g


def chokepoints(grid: np.ndarray, start: Cell, goal: Cell) -> tuple[int, int]:
    """(articulation points of the start's component, those separating start from goal)."""
    s, t = tuple(start), tuple(goal)
    labels, _ = ndimage.label(~grid)  # 4-connected by default
    comp = free_graph(labels != labels[s])  # the start's component only
    blocks = list(nx.biconnected_components(comp))
    seen: dict[Cell, int] = {}
    for block in blocks:
        for v in block:
            seen[v] = seen.get(v, 0) + 1
    cuts = {v for v, n in seen.items() if n > 1}  # in two blocks = an articulation point
    if t not in comp:
        return len(cuts), 0
    return len(cuts), len(_separators(blocks, cuts, s, t))


def _separators(blocks: list[set[Cell]], cuts: set[Cell], s: Cell, t: Cell) -> set[Cell]:
    """Cut vertices on the block-cut tree path from s to t (every s-t path crosses them)."""
    tree = nx.Graph()
    for i, block in enumerate(blocks):
        for v in block:
            if v in cuts or v in (s, t):
                tree.add_edge(("block", i), v)
    if s not in tree or t not in tree:
        return set()
    path = nx.shortest_path(tree, s, t)
    return {v for v in path if v in cuts and v not in (s, t) and not isinstance(v[0], str)}
