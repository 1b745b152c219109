"""The ``route`` part: keep the drone on a low-risk route to the goal, with progress.

A one-step risk mask cannot choose a path, only refuse a move (docs/shield.md, "Risk"):
under wind every move beside an obstacle carries q/2, and masking those moves strands the
drone. ``route`` plans instead. Over the cells the drone knows (obstacles sensed, cells
read free or flown through; unknown cells priced by an assumed obstacle density) it keeps
a distance field V to the goal in which the move d from cell c costs

    1 + weight * -log(1 - r(c, d)),   r(c, d) = (1 - q) b(c + d) + q/2 (b(left) + b(right))

with ``b`` a cell's chance of being blocked: 1 for a known obstacle or the grid edge, 0
for a cell flown through, ``p ** n`` for a cell read free n times, the density for a cell
never read (as a side cell; as a target it will be read before entry, so ``p``). The sum
of ``-log(1 - r)`` along a path is ``-log P(no collision)``, so the field trades steps for
survival at ``weight`` steps per unit of log-risk. A side cell known blocked costs a move
``1 + weight * 0.0253`` at q = 0.05.

Allowed moves are the *progress moves*: ``cost(c, d) + V(c + d) <= V(c) + tolerance``,
with ``cost`` from this step's sensing (exact) and 0 <= tolerance < 1. With the ``risk``
part also on, those with a one-step risk above delta are dropped when a progress move at
or under delta exists, else the least risky progress moves are kept. The navigator's own
preference decides among what is left (the mask's rule). On a field that has not been
replanned, every progress move lowers V by at least ``1 - tolerance``; the field is
replanned when a new obstacle is sensed or no progress move is left, and a replan on an
unchanged map gives the same field, so the drone cannot loop for ever (see
:func:`progress_moves`). Where V is infinite (no path on the known map, unknown cells
counted free) the drone halts, as the planner does.

Fields are computed for all replanning drones at once: one Dijkstra
(``scipy.sparse.csgraph``) over their grids side by side, from every goal.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from assure.errors import InputError
from assure.world.actions import MOVES

DEFAULT_WEIGHT = 120.0
DEFAULT_TOLERANCE = 0.5
DEFAULT_DENSITY = 0.125
REPLAN_CHUNK = 256
"""Drones planned in one graph (about 1 MB of edges per 32x32 drone)."""


@dataclass(frozen=True)
class RouteOptions:
    """How the route part prices risk against path length."""

    weight: float = DEFAULT_WEIGHT
    """Steps of detour worth one unit of -log(survival): at 40, a move past one known
    obstacle (risk q/2 = 0.025 at q = 0.05) costs two steps."""
    tolerance: float = DEFAULT_TOLERANCE
    """How far above the best a move's cost-to-go may be and still count as progress, in
    [0, 1): below 1, so every progress move lowers the field."""
    density: float = DEFAULT_DENSITY
    """Assumed chance that a cell never read is an obstacle (128 of 1024 cells)."""

    def __post_init__(self) -> None:
        if not (math.isfinite(self.weight) and self.weight >= 0.0):
            raise InputError(f"route weight {self.weight!r} must be a finite number >= 0")
        if not (math.isfinite(self.tolerance) and 0.0 <= self.tolerance < 1.0):
            raise InputError(f"route tolerance {self.tolerance!r} must be in [0, 1)")
        if not (math.isfinite(self.density) and 0.0 <= self.density < 1.0):
            raise InputError(f"route density {self.density!r} must be in [0, 1)")


def cell_chances(known: np.ndarray, visited: np.ndarray, reads: np.ndarray,
                 miss: float, unknown: float) -> np.ndarray:
    """Each cell's chance (m, W, H) of being blocked, with ``unknown`` for cells never read."""
    read = miss ** np.maximum(reads, 1).astype(np.float64)
    chance = np.where(reads > 0, read, unknown)
    return np.where(known, 1.0, np.where(visited, 0.0, chance))


def _pad(grid: np.ndarray, value: float) -> np.ndarray:
    return np.pad(grid, ((0, 0), (1, 1), (1, 1)), constant_values=value)


def move_costs(known: np.ndarray, visited: np.ndarray, reads: np.ndarray, wind: float,
               miss: float, opt: RouteOptions) -> np.ndarray:
    """Cost (m, W, H, 4) of each move from each cell: its wind risk priced by ``weight``;
    inf into known obstacles and off the grid."""
    side = _pad(cell_chances(known, visited, reads, miss, opt.density), 1.0)
    w, h = known.shape[1:]
    costs = np.empty((*known.shape, 4))
    for d, (dx, dy) in enumerate(MOVES):
        (lx, ly), (rx, ry) = MOVES[(d - 1) % 4], MOVES[(d + 1) % 4]
        into = side[:, 1 + dx : 1 + dx + w, 1 + dy : 1 + dy + h]
        sides = (side[:, 1 + lx : 1 + lx + w, 1 + ly : 1 + ly + h]
                 + side[:, 1 + rx : 1 + rx + w, 1 + ry : 1 + ry + h])
        risk = np.minimum(wind / 2.0 * sides, 1.0)
        costs[..., d] = np.where(into >= 1.0, np.inf, 1.0 - opt.weight * np.log1p(-risk))
    return costs


def step_costs(risk: np.ndarray, weight: float) -> np.ndarray:
    """Cost (B, 4) of each move now, from its exact one-step risk."""
    with np.errstate(divide="ignore"):
        return 1.0 - weight * np.log1p(-np.minimum(risk, 1.0))


def route_fields(costs: np.ndarray, known: np.ndarray, goal: np.ndarray) -> np.ndarray:
    """Least cost to the goal (m, W, H) over ``costs`` (inf: no path on the known map)."""
    m, w, h = known.shape
    n = w * h
    ids = np.arange(m * n).reshape(m, w, h)
    src, dst, weights = [], [], []
    for d, (dx, dy) in enumerate(MOVES):
        xs = slice(max(0, -dx), w - max(0, dx))
        ys = slice(max(0, -dy), h - max(0, dy))
        c = costs[:, xs, ys, d]
        ok = np.isfinite(c) & ~known[:, xs, ys]
        here = ids[:, xs, ys]
        there = ids[:, max(0, dx) : w + min(0, dx), max(0, dy) : h + min(0, dy)]
        # Reversed edges: a search from the goal gives every cell's cost to reach it.
        src.append(there[ok])
        dst.append(here[ok])
        weights.append(c[ok])
    # Imported here: every command's parser reaches this module, few plan routes.
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import dijkstra

    graph = csr_matrix((np.concatenate(weights), (np.concatenate(src), np.concatenate(dst))),
                       shape=(m * n, m * n))
    goals = ids[np.arange(m), goal[:, 0], goal[:, 1]]
    dist = dijkstra(graph, directed=True, indices=goals, min_only=True)
    return dist.reshape(m, w, h)


def progress_moves(here: np.ndarray, after: np.ndarray, now: np.ndarray,
                   tolerance: float) -> np.ndarray:
    """Bool (B, 4): moves whose cost now plus the field beyond is within ``tolerance`` of
    the field here. With ``now >= 1`` and ``tolerance < 1`` each such move lowers the field
    by at least ``1 - tolerance`` (the no-livelock argument)."""
    total = now + after
    return np.isfinite(total) & np.isfinite(here)[:, None] & (
        total <= here[:, None] + tolerance)


def least_risky_progress(progress: np.ndarray, risk: np.ndarray, delta: float | None
                         ) -> tuple[np.ndarray, np.ndarray]:
    """(allowed (B, 4), rows whose progress moves were all above delta (B,)): progress moves
    at or under delta, else the least risky progress moves; every progress move when
    ``delta`` is None (no risk part)."""
    if delta is None:
        return progress, np.zeros(len(progress), dtype=bool)
    under = progress & (risk <= delta)
    none = ~under.any(axis=1) & progress.any(axis=1)
    open_risk = np.where(progress, risk, np.inf)
    least = progress & (open_risk <= open_risk.min(axis=1, keepdims=True))
    return np.where(none[:, None], least, under), none


@dataclass
class RouteMap:
    """The route part's field per drone and what it was planned on."""

    field: np.ndarray
    """Least cost to the goal (B, W, H) when last planned."""
    planned: np.ndarray
    """Bool (B,): a field exists for this episode."""
    n_known: np.ndarray
    """Obstacles known when last planned (B,): a new one triggers a replan."""
    replans: np.ndarray
    """Replans per episode (the part's cost)."""

    @classmethod
    def empty(cls, n: int, size: tuple[int, int]) -> RouteMap:
        return cls(np.full((n, *size), np.inf), np.zeros(n, dtype=bool),
                   np.zeros(n, dtype=np.int64), np.zeros(n, dtype=np.int64))

    def reset(self, index: np.ndarray) -> None:
        self.field[index] = np.inf
        for arr in (self.planned, self.n_known, self.replans):
            arr[index] = 0

    def replan(self, idx: np.ndarray, known: np.ndarray, visited: np.ndarray,
               reads: np.ndarray, goal: np.ndarray, model: tuple[float, float],
               opt: RouteOptions) -> None:
        """Fresh fields for the drones at ``idx`` on everything they know now."""
        # In chunks: one graph of every drone at the first step would take gigabytes.
        for part in np.array_split(idx, -(-len(idx) // REPLAN_CHUNK)):
            costs = move_costs(known[part], visited[part], reads[part], *model, opt)
            self.field[part] = route_fields(costs, known[part], goal[part])
        self.planned[idx] = True
        self.n_known[idx] = known[idx].sum(axis=(1, 2))
        self.replans[idx] += 1

    def values(self, position: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(field here (B,), field at the N, E, S, W neighbours (B, 4), inf off the grid)."""
        rows = np.arange(len(position))
        w, h = self.field.shape[1:]
        cells = position[:, None, :] + MOVES[None, :, :]
        inside = (cells[..., 0] >= 0) & (cells[..., 0] < w) & (cells[..., 1] >= 0) & (
            cells[..., 1] < h)
        cx, cy = np.clip(cells[..., 0], 0, w - 1), np.clip(cells[..., 1], 0, h - 1)
        after = np.where(inside, self.field[rows[:, None], cx, cy], np.inf)
        return self.field[rows, position[:, 0], position[:, 1]], after
