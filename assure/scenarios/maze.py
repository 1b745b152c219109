"""``maze``: a perfect maze by the recursive backtracker, optionally with loops.

Description: maze cells sit at even coordinates, walls between them; a depth-first
carve (iterative, seeded) opens one passage per step, giving a single path between any
two cells. ``loops`` extra walls between cells are then removed. Start and goal are
random maze cells at least ``min_distance`` apart. Solvable: the carve spans every cell.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.scenarios.family import Draft, Family, Size, need
from assure.scenarios.shapes import pick, rect

Cell = tuple[int, int]
_STEPS = ((0, 2), (2, 0), (0, -2), (-2, 0))


def carve(size: Size, rng: np.random.Generator) -> set[Cell]:
    """Free cells of a perfect maze on the even-coordinate lattice of ``size``."""
    w, h = size
    start = (0, 0)
    free, stack = {start}, [start]
    while stack:
        x, y = stack[-1]
        nxt = [
            (x + dx, y + dy) for dx, dy in _STEPS
            if 0 <= x + dx < w and 0 <= y + dy < h and (x + dx, y + dy) not in free
        ]
        if not nxt:
            stack.pop()
            continue
        cell = nxt[int(rng.integers(len(nxt)))]
        free |= {cell, ((x + cell[0]) // 2, (y + cell[1]) // 2)}
        stack.append(cell)
    return free


def inner_walls(size: Size, free: set[Cell]) -> list[Cell]:
    """Blocked cells that sit between two maze cells (removing one makes a loop)."""
    w, h = size
    out = []
    for x in range(w):
        for y in range(h):
            if (x, y) in free or (x % 2 == 0) == (y % 2 == 0):
                continue
            pair = ((x - 1, y), (x + 1, y)) if x % 2 else ((x, y - 1), (x, y + 1))
            if all(c in free for c in pair):
                out.append((x, y))
    return out


class Maze(Family):
    """Recursive-backtracker mazes (see the module docstring)."""

    name = "maze"
    defaults: dict[str, Any] = {"loops": 0, "min_distance": 8}

    def check(self, size: Size, p: dict[str, Any]) -> None:
        w, h = size
        need(p["loops"] >= 0, "loops", f"{p['loops']}: must be zero or more")
        most = (w // 2) * ((h + 1) // 2) + (h // 2) * ((w + 1) // 2)
        need(p["loops"] <= most, "loops", f"{p['loops']}: a {w}x{h} maze has fewer walls")
        reach = 2 * ((w - 1) // 2) + 2 * ((h - 1) // 2)
        need(
            0 <= p["min_distance"] <= reach, "min_distance",
            f"{p['min_distance']}: maze cells of a {w}x{h} grid are at most {reach} apart",
        )

    def build(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft | None:
        free = carve(size, rng)
        walls = inner_walls(size, free)
        for i in rng.permutation(len(walls))[: p["loops"]]:
            free.add(walls[i])
        cells = [c for c in free if c[0] % 2 == 0 and c[1] % 2 == 0]
        goal = pick(rng, cells)
        far = [c for c in cells if abs(c[0] - goal[0]) + abs(c[1] - goal[1]) >= p["min_distance"]]
        if not far:
            return None
        blocked = rect(0, 0, size[0] - 1, size[1] - 1) - free
        return Draft(size, frozenset(blocked), pick(rng, far), goal)
