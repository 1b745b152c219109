"""``open-field``: a few scattered obstacles, the control case.

Description: ``round(density * W * H)`` random obstacles (at most 10%), start and goal at
least ``min_distance`` apart. What every navigator should pass. Solvable.
"""

from __future__ import annotations

from typing import Any

from assure.scenarios.dense_clutter import DenseClutter, check_min_distance
from assure.scenarios.family import Size, need


class OpenField(DenseClutter):
    """Few obstacles (see the module docstring): dense clutter's sampling, a low density."""

    name = "open-field"
    defaults: dict[str, Any] = {"density": 0.03, "min_distance": 8}
    symmetric = False
    max_tries = 50
    retry_key = "density"

    def check(self, size: Size, p: dict[str, Any]) -> None:
        d = p["density"]
        need(0.0 <= d <= 0.1, "density", f"{d:g}: an open field has at most 10% obstacles")
        check_min_distance(size, p)
