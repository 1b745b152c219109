"""``pocket``: the start or the goal inside a walled pocket with one narrow entrance.

Description: a square room of ``interior`` x ``interior`` free cells is walled round; its
one entrance, ``entrance`` cells wide, is in the wall facing ``away`` from the other
endpoint (or to the ``side``, or ``toward`` it). ``inside`` says which endpoint is in
the room. Canonical orientation: other endpoint west of the room. Solvable: the room has
a free ring round it and the entrance opens onto it.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.scenarios.family import Draft, Family, Size, need
from assure.scenarios.shapes import hline, pick, randint, rect, ring, vline

Cell = tuple[int, int]


def entrance_cells(x0: int, y0: int, n: int, width: int, facing: str) -> set[Cell]:
    """The wall cells opened for the entrance of a room with interior (x0, y0)..+n-1."""
    lo = (n - width) // 2
    if facing == "away":  # east wall
        return vline(x0 + n, y0 + lo, y0 + lo + width - 1)
    if facing == "toward":  # west wall
        return vline(x0 - 1, y0 + lo, y0 + lo + width - 1)
    return hline(x0 + lo, x0 + lo + width - 1, y0 + n)  # north wall


class Pocket(Family):
    """An endpoint in a room with one narrow way in (see the module docstring)."""

    name = "pocket"
    defaults: dict[str, Any] = {"inside": "goal", "interior": 3, "entrance": 1, "facing": "away"}
    choices = {"inside": ("goal", "start"), "facing": ("away", "side", "toward")}

    def check(self, size: Size, p: dict[str, Any]) -> None:
        w, h = size
        n = p["interior"]
        need(n >= 1, "interior", f"{n}: must be at least 1")
        need(
            n + 4 <= min(w, h) and n + 5 <= w, "interior",
            f"{n}: the room (walls and a free ring round it) does not fit a {w}x{h} grid; "
            f"use at most {min(h - 4, w - 5)}",
        )
        need(
            1 <= p["entrance"] <= n, "entrance",
            f"{p['entrance']}: must be between 1 and the interior {n}",
        )

    def build(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft:
        w, h = size
        n = p["interior"]
        x0, y0 = randint(rng, 3, w - 2 - n), randint(rng, 2, h - 2 - n)
        walls = ring(x0 - 1, y0 - 1, x0 + n, y0 + n)
        walls -= entrance_cells(x0, y0, n, p["entrance"], p["facing"])
        inner = pick(rng, rect(x0, y0, x0 + n - 1, y0 + n - 1))
        other = (randint(rng, 0, x0 - 3), randint(rng, 0, h - 1))
        start, goal = (other, inner) if p["inside"] == "goal" else (inner, other)
        return Draft(size, frozenset(walls), start, goal)
