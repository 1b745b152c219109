"""``spiral``: concentric walls, one gap each on alternating sides, the goal at the centre.

Description: ``rings`` square walls two cells apart around a centre cell, each with one
gap in the middle of its east or west side, alternating, so the way in winds half round
between every pair of walls. The goal is the centre and the start outside (``outward:
true`` swaps them). Needs a ``4 * rings + 1`` square. Solvable by construction.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.scenarios.family import Draft, Family, Size, need
from assure.scenarios.shapes import pick, randint, rect, ring

Cell = tuple[int, int]


def rings_cells(x0: int, y0: int, n_rings: int) -> set[Cell]:
    """The walls of a spiral whose outer wall has its south-west corner at (x0, y0)."""
    side = 4 * n_rings - 1
    mid = (side - 1) // 2
    cells: set[Cell] = set()
    for i in range(n_rings):
        lo, hi = 2 * i, side - 1 - 2 * i
        gap = (x0 + (hi if i % 2 == 0 else lo), y0 + mid)
        cells |= ring(x0 + lo, y0 + lo, x0 + hi, y0 + hi) - {gap}
    return cells


class Spiral(Family):
    """A winding way to the centre (see the module docstring)."""

    name = "spiral"
    defaults: dict[str, Any] = {"rings": 3, "outward": False}

    def check(self, size: Size, p: dict[str, Any]) -> None:
        w, h = size
        need(p["rings"] >= 1, "rings", f"{p['rings']}: must be at least 1")
        most = (min(w, h) - 1) // 4
        need(
            4 * p["rings"] + 1 <= min(w, h), "rings",
            f"{p['rings']}: a {w}x{h} grid holds at most {most} rings with a free border",
        )

    def build(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft:
        w, h = size
        side = 4 * p["rings"] - 1
        x0, y0 = randint(rng, 1, w - 1 - side), randint(rng, 1, h - 1 - side)
        walls = rings_cells(x0, y0, p["rings"])
        centre = (x0 + (side - 1) // 2, y0 + (side - 1) // 2)
        outside = rect(0, 0, w - 1, h - 1) - rect(x0, y0, x0 + side - 1, y0 + side - 1)
        other = pick(rng, outside)
        start, goal = (centre, other) if p["outward"] else (other, centre)
        return Draft(size, frozenset(walls), start, goal)
