"""``wall-gap``: a long wall with a single gap away from the straight line.

Description: a wall ``thickness`` columns thick runs from the south edge to the north edge
between start (west) and goal (east); its one gap, ``gap`` cells wide, lies at least
``offset`` rows from the start's and the goal's rows, both on one side of it, so
the straight line meets the wall and the way through is off to one side. Solvable.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.scenarios.family import Draft, Family, Size, need
from assure.scenarios.shapes import randint, rect

Cell = tuple[int, int]


class WallGap(Family):
    """A wall with one gap off the straight line (see the module docstring)."""

    name = "wall-gap"
    defaults: dict[str, Any] = {"offset": 4, "gap": 1, "thickness": 1}

    def check(self, size: Size, p: dict[str, Any]) -> None:
        w, h = size
        need(p["gap"] >= 1, "gap", f"{p['gap']}: must be at least 1")
        need(p["thickness"] >= 1, "thickness", f"{p['thickness']}: must be at least 1")
        need(p["offset"] >= 1, "offset", f"{p['offset']}: must be at least 1")
        need(
            p["thickness"] + 2 <= w, "thickness",
            f"{p['thickness']}: the wall leaves no room for start and goal on a {w}x{h} grid",
        )
        need(
            p["gap"] + p["offset"] <= h - 1, "offset",
            f"{p['offset']}: gap {p['gap']} plus offset {p['offset']} do not fit {h} rows; "
            f"use offset <= {h - 1 - p['gap']}",
        )

    def build(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft:
        w, h = size
        gap, off = p["gap"], p["offset"]
        x0 = randint(rng, 1, w - 1 - p["thickness"])
        x1 = x0 + p["thickness"] - 1
        g0 = randint(rng, 0, h - gap - off)  # the gap, with rows for the endpoints above it
        rows = range(g0 + gap - 1 + off, h)
        if rng.random() < 0.5:  # or the mirror image: gap high, endpoints below it
            g0 = h - gap - g0
            rows = range(0, g0 - off + 1)
        wall = rect(x0, 0, x1, h - 1) - rect(x0, g0, x1, g0 + gap - 1)
        start = (randint(rng, 0, x0 - 1), randint(rng, rows[0], rows[-1]))
        goal = (randint(rng, x1 + 1, w - 1), randint(rng, rows[0], rows[-1]))
        return Draft(size, frozenset(wall), start, goal)
