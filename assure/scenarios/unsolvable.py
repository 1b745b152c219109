"""``unsolvable``: the goal (or the start) sealed off, for the safe-halt requirement.

Description: ``how: room`` walls the ``sealed`` endpoint into a closed room of
``interior`` x ``interior`` cells (the grid edge may close one side); ``how: wall`` runs
an unbroken wall from the south edge to the north edge between start and goal.
``density`` adds random clutter elsewhere. Never solvable: the drone should halt safely
rather than wander until the step limit or collide.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.scenarios.family import Draft, Family, Size, need
from assure.scenarios.shapes import pick, randint, rect, ring, scatter, vline

Cell = tuple[int, int]


class Unsolvable(Family):
    """Sealed-off endpoints (see the module docstring)."""

    name = "unsolvable"
    solvable = False
    defaults: dict[str, Any] = {"how": "room", "sealed": "goal", "interior": 1, "density": 0.05}
    choices = {"how": ("room", "wall"), "sealed": ("goal", "start")}

    def check(self, size: Size, p: dict[str, Any]) -> None:
        w, h = size
        need(p["interior"] >= 1, "interior", f"{p['interior']}: must be at least 1")
        need(
            p["interior"] + 3 <= min(w, h), "interior",
            f"{p['interior']}: the room leaves no outside on a {w}x{h} grid",
        )
        need(0.0 <= p["density"] <= 0.3, "density", f"{p['density']:g}: must be in 0..0.3")

    def build(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft | None:
        w, h = size
        if p["how"] == "wall":
            x = randint(rng, 1, w - 2)
            walls, inside = vline(x, 0, h - 1), rect(x + 1, 0, w - 1, h - 1)
            outside = rect(0, 0, x - 1, h - 1)
        else:
            n = p["interior"]
            x0, y0 = randint(rng, 0, w - n), randint(rng, 0, h - n)
            inside = rect(x0, y0, x0 + n - 1, y0 + n - 1) & rect(0, 0, w - 1, h - 1)
            walls = ring(x0 - 1, y0 - 1, x0 + n, y0 + n)
            outside = rect(0, 0, w - 1, h - 1) - inside - walls
        sealed = pick(rng, inside)
        clutter = scatter(rng, size, int(round(p["density"] * w * h)), walls | inside | {sealed})
        free_out = outside - clutter
        if not free_out:
            return None
        other = pick(rng, free_out)
        start, goal = (other, sealed) if p["sealed"] == "goal" else (sealed, other)
        return Draft(size, frozenset(walls | clutter), start, goal)
