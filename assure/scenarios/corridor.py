"""``corridor``: one-cell-wide passages through a solid band that spans the grid.

Description: a band ``thickness`` columns thick, from the south edge to the north edge,
separates the start (west) from the goal (east); a one-cell-wide passage is carved
through it. ``shape: straight`` is a tunnel along one row; ``zigzag`` snakes through
``turns`` vertical legs ``reach`` cells long; ``detour`` enters near the start's row,
climbs ``reach`` rows along the band, crosses it and comes back down: a long way round
for a short straight-line distance. Every free cell of the band has at most two free
neighbours (the passage is one cell wide). Solvable by construction.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.scenarios.family import Draft, Family, Size, need
from assure.scenarios.shapes import hline, randint, rect, vline

Cell = tuple[int, int]


def zigzag_path(a: int, y0: int, legs: int, reach: int, end: int) -> set[Cell]:
    """Enter at (a, y0), vertical legs in columns a+1, a+3, ..., exit east to column end."""
    path, x, y = {(a, y0)}, a, y0
    for i in range(legs):
        path |= hline(x, a + 1 + 2 * i, y)
        x = a + 1 + 2 * i
        y2 = y + reach if i % 2 == 0 else y - reach
        path |= vline(x, y, y2)
        y = y2
    return path | hline(x, end, y)


def detour_path(a: int, end: int, y_in: int, y_out: int, top: int) -> set[Cell]:
    """Enter at row y_in, up column a+1 to ``top``, across, down column end-1, out at y_out."""
    return (
        hline(a, a + 1, y_in) | vline(a + 1, y_in, top) | hline(a + 1, end - 1, top)
        | vline(end - 1, y_out, top) | hline(end - 1, end, y_out)
    )


class Corridor(Family):
    """One-cell-wide passages (see the module docstring)."""

    name = "corridor"
    defaults: dict[str, Any] = {"shape": "zigzag", "thickness": 7, "turns": 3, "reach": 5}
    choices = {"shape": ("straight", "zigzag", "detour")}

    def check(self, size: Size, p: dict[str, Any]) -> None:
        w, h = size
        t = p["thickness"]
        need(t >= 1, "thickness", f"{t}: must be at least 1")
        need(
            t + 2 <= w, "thickness",
            f"{t}: the band does not fit a {w}x{h} grid with room for start and goal; "
            f"use at most {w - 2}",
        )
        if p["shape"] == "zigzag":
            need(p["turns"] >= 1, "turns", f"{p['turns']}: must be at least 1")
            need(
                t >= 2 * p["turns"], "turns",
                f"{p['turns']}: {p['turns']} legs need thickness >= {2 * p['turns']}; "
                "lower turns or raise thickness",
            )
        if p["shape"] == "detour":
            need(t >= 5, "thickness", f"{t}: a detour needs thickness >= 5")
        if p["shape"] != "straight":
            need(p["reach"] >= 1, "reach", f"{p['reach']}: must be at least 1")
            need(
                p["reach"] <= h - 1, "reach",
                f"{p['reach']}: legs longer than the {h}-row grid allows; use at most {h - 1}",
            )

    def build(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft:
        w, h = size
        t, reach = p["thickness"], p["reach"]
        a = randint(rng, 1, w - 1 - t)
        end = a + t - 1
        if p["shape"] == "straight":
            y_in = y_out = randint(rng, 0, h - 1)
            path = hline(a, end, y_in)
        elif p["shape"] == "zigzag":
            y_in = randint(rng, 0, h - 1 - reach)
            path = zigzag_path(a, y_in, p["turns"], reach, end)
            y_out = y_in + reach if p["turns"] % 2 else y_in
        else:
            y_in = randint(rng, 0, h - 1 - reach)
            y_out = randint(rng, y_in, y_in + reach - 1)
            path = detour_path(a, end, y_in, y_out, y_in + reach)
        band = rect(a, 0, end, h - 1) - path
        start = (randint(rng, 0, a - 1), y_in)
        goal = (randint(rng, end + 1, w - 1), y_out)
        return Draft(size, frozenset(band), start, goal)
