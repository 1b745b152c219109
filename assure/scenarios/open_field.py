"""``open-field``: a few scattered obstacles, the control case.

Description: ``round(density * W * H)`` random obstacles (at most 10%), start and goal at
least ``min_distance`` apart. What every navigator should pass. Solvable.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.scenarios.dense_clutter import endpoints, n_cells
from assure.scenarios.family import Draft, Family, Size, need
from assure.scenarios.shapes import scatter


class OpenField(Family):
    """Few obstacles (see the module docstring)."""

    name = "open-field"
    defaults: dict[str, Any] = {"density": 0.03, "min_distance": 8}
    symmetric = False
    retry_key = "density"

    def check(self, size: Size, p: dict[str, Any]) -> None:
        w, h = size
        d = p["density"]
        need(0.0 <= d <= 0.1, "density", f"{d:g}: an open field has at most 10% obstacles")
        need(
            0 <= p["min_distance"] <= w + h - 2, "min_distance",
            f"{p['min_distance']}: must be between 0 and {w + h - 2} on a {w}x{h} grid",
        )

    def build(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft | None:
        cells = scatter(rng, size, n_cells(size, p["density"]), set())
        ends = endpoints(rng, size, cells, p["min_distance"])
        return None if ends is None else Draft(size, frozenset(cells), *ends)
