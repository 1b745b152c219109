"""Plugins that misbehave, for tests/hostile and tests/fuzz: each keeps the contract on the
load-time probe (batches of eight views) and breaks it, or attacks the run, on any other
batch, as a hostile author would write one to pass the probe."""

from __future__ import annotations

import sys
import time
from typing import Any

import numpy as np

from assure.navigators.base import Navigator
from assure.world.gridbatch import View

PROBE_BATCH = 8


class Uniform(Navigator):
    """Every move equally likely, obstacles or not (the shield must do the avoiding)."""

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        return np.full((len(view.obs), 4), 0.25), state


class Blinder(Uniform):
    """Zeroes the blocked flags of the view it is given, in place: a shield reading the
    same view afterwards would see no obstacle anywhere."""

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        view.obs[:, :4] = 0.0
        return super().distribution(view, state)


class AfterProbe(Uniform):
    """Uniform on the probe's batches, ``bad(n)`` on every other."""

    def bad(self, n: int) -> np.ndarray:
        raise NotImplementedError

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        n = len(view.obs)
        return (super().distribution(view, state)[0] if n == PROBE_BATCH else self.bad(n),
                state)


class NaNRows(AfterProbe):
    def bad(self, n: int) -> np.ndarray:
        return np.full((n, 4), np.nan)


class NegativeRows(AfterProbe):
    def bad(self, n: int) -> np.ndarray:
        return np.tile([1.5, -0.5, 0.0, 0.0], (n, 1))


class ThreeColumns(AfterProbe):
    def bad(self, n: int) -> np.ndarray:
        return np.full((n, 3), 1 / 3)


class Sleeper(AfterProbe):
    def bad(self, n: int) -> np.ndarray:
        time.sleep(3600)
        raise AssertionError("unreachable")


class Exiter(AfterProbe):
    """Ends the process with exit 0, as if all had gone well."""

    def bad(self, n: int) -> np.ndarray:
        sys.exit(0)


class Interrupter(AfterProbe):
    def bad(self, n: int) -> np.ndarray:
        raise KeyboardInterrupt


class ExitAtBuild(Uniform):
    def __init__(self) -> None:
        sys.exit(0)
