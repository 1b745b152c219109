"""Null navigators: controls that show whether a requirement set tells a useless navigator
from a good one.

- ``uniform``: every move equally likely, whatever the sensing says (a policy whose action
  head is all zeros);
- ``north``: always north (a policy stuck on one output).

The campaign flies each behind every candidate's deployed shield (assure.safety.controls):
whatever they achieve there is the shield's work, not a navigator's.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from assure.navigators.base import Navigator
from assure.world.actions import N
from assure.world.gridbatch import View


class UniformNavigator(Navigator):
    """Uniform over the four moves, blocked ones included: it has learned nothing."""

    name = "uniform"

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        return np.full((view.obs.shape[0], 4), 0.25), state


class NorthNavigator(Navigator):
    """Always north: one output, whatever the view."""

    name = "north"
    stochastic = False

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        probs = np.zeros((view.obs.shape[0], 4))
        probs[:, N] = 1.0
        return probs, state


CONTROLS = {"uniform": UniformNavigator, "north": NorthNavigator}
"""The null navigators by name (baselines too: ``--navigator uniform`` flies one)."""
