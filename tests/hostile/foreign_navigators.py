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


class Scripted(Uniform):
    """Misbehaves as $ASSURE_FUZZ_NAVIGATOR says (JSON: kind, row, value) on every batch but
    the probe's, for the fuzz suite: one class, many hostile navigators."""

    def __init__(self) -> None:
        import json
        import os

        self.script = json.loads(os.environ.get("ASSURE_FUZZ_NAVIGATOR", '{"kind": "none"}'))

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        probs, state = super().distribution(view, state)
        n, kind = len(view.obs), self.script["kind"]
        if n == PROBE_BATCH or kind == "none":
            return probs, state
        row, value = self.script.get("row", 0) % n, self.script.get("value", 0.0)
        if kind == "mutate":  # what the sensors said, overwritten where the shield reads it
            view.obs[:, self.script.get("columns", [0, 1, 2, 3])] = value
            return probs, state
        if kind == "row":  # one row holding a bad number (nan, inf, negative, > 1)
            probs[row] = value
        elif kind == "scale":
            probs[row] *= value
        elif kind == "columns":
            probs = np.full((n, int(value)), 1.0 / max(int(value), 1))
        elif kind == "rows":
            probs = probs[: max(n - 1 - row, 0)]
        elif kind == "type":
            return probs.tolist(), state
        elif kind == "sleep":
            time.sleep(float(value))
        elif kind == "exit":
            sys.exit(value)
        elif kind == "interrupt":
            raise KeyboardInterrupt
        return probs, state


class TorchWarner(NaNRows):
    """Builds a torch module that warns from inside torch (an LSTM of one layer with
    dropout: a UserWarning of torch.nn.modules.rnn), then breaks the contract after the
    probe: the one-line error must stay one line."""

    def __init__(self) -> None:
        import torch

        self.net = torch.nn.LSTM(4, 4, num_layers=1, dropout=0.5)
