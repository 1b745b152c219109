"""The falsifier's moves: random clutter layouts and small random edits of a layout."""

from __future__ import annotations

import numpy as np

from assure.world.actions import MOVES
from assure.world.geometry import is_solvable
from assure.world.layout import Layout


def solvable_mask(layouts: list[Layout]) -> np.ndarray:
    """Bool per layout of one size: can the start reach the goal (one batched wavefront)."""
    if not layouts:
        return np.zeros(0, dtype=bool)
    blocked = np.stack([lay.blocked_grid() for lay in layouts])
    start = np.array([lay.start for lay in layouts])
    goal = np.array([lay.goal for lay in layouts])
    return is_solvable(blocked, start, goal)


def random_layout(size: int, density: tuple[float, float], rng: np.random.Generator) -> Layout:
    """Uniform clutter at a density drawn from ``density``; start and goal on free cells."""
    d = float(rng.uniform(*density))
    n_cells = size * size
    k = min(int(round(d * n_cells)), n_cells - 2)
    order = rng.permutation(n_cells)
    cells = [divmod(int(c), size) for c in order[:k]]
    goal, start = divmod(int(order[k]), size), divmod(int(order[k + 1]), size)
    return Layout.create([size, size], cells, start, goal)


def mutate(layout: Layout, rng: np.random.Generator, n_ops: int) -> Layout:
    """``n_ops`` random edits: add, remove or move an obstacle, move the start or goal."""
    w, h = layout.size
    obs, ends = set(layout.obstacles), [layout.start, layout.goal]
    for _ in range(n_ops):
        op = int(rng.integers(5))
        if op == 0:
            cell = (int(rng.integers(w)), int(rng.integers(h)))
            if cell not in ends:
                obs.add(cell)
        elif op == 1 and obs:
            obs.discard(sorted(obs)[int(rng.integers(len(obs)))])
        elif op == 2 and obs:
            old = sorted(obs)[int(rng.integers(len(obs)))]
            new = _step(old, rng, w, h)
            if new not in obs and new not in ends:
                obs.discard(old)
                obs.add(new)
        elif op >= 3:
            j = op - 3
            new = _step(ends[j], rng, w, h) if rng.random() < 0.7 else (
                int(rng.integers(w)), int(rng.integers(h)))
            if new not in obs and new != ends[1 - j]:
                ends[j] = new
    return Layout(layout.size, tuple(sorted(obs)), ends[0], ends[1])


def _step(cell: tuple[int, int], rng: np.random.Generator, w: int, h: int) -> tuple[int, int]:
    dx, dy = MOVES[int(rng.integers(4))]
    return min(max(cell[0] + int(dx), 0), w - 1), min(max(cell[1] + int(dy), 0), h - 1)
