"""The boundary around a navigator from outside: what it is given and what it gives back.

:class:`GuardedNavigator` is what :func:`assure.navigators.registry.checked` returns for
every plugin, ONNX file and policy folder. On every call, not only on the load-time probe:

- it is given its own copy of the view, so a navigator that writes into ``view.obs`` (zeroing
  the blocked flags) cannot blind the shield and monitors, which read the view the sensors
  produced;
- its probabilities are checked (shape (B, 4), finite, non-negative, each row summing to 1 or
  all zero) and its moves (0..3, HALT or HOVER, one per view): a refused row fails the run
  with one line (a NaN row used to become a halt, a (B, 3) row used to fly);
- it runs under the time bound of :mod:`assure.navigators.bound`, and whatever it raises
  (``SystemExit`` too) is one line naming the navigator and the call.

The checks are a few vectorised numpy reductions per step; the detailed message is built
only when one fails.
"""

from __future__ import annotations

from dataclasses import replace
from typing import Any

import numpy as np

from assure.navigators import contract
from assure.navigators.base import Navigator
from assure.navigators.bound import ForeignFailure, call_bounded
from assure.world.actions import HOVER
from assure.world.gridbatch import View


def _own_copy(view: View) -> View:
    """A copy of ``view`` the foreign navigator may write into without effect."""
    active = None if view.active is None else view.active.copy()
    return replace(view, obs=view.obs.copy(), position=view.position.copy(),
                   goal=view.goal.copy(), active=active)


def rows_ok(probs: np.ndarray, stochastic: bool) -> bool:
    """Whether every row is finite, >= 0 and sums to 1 or is all zero (cheap: 3 reductions)."""
    sums = probs.sum(axis=1)
    if not (np.isfinite(sums).all() and probs.min(initial=0.0) >= 0):
        return False
    if not ((np.abs(sums - 1) <= contract.SUM_TOLERANCE) | (sums == 0)).all():
        return False
    return stochastic or bool(((probs > 0).sum(axis=1) <= 1).all())


class GuardedNavigator(Navigator):
    """``inner`` behind the boundary above; every other attribute is the inner one's."""

    def __init__(self, inner: Navigator) -> None:
        self.inner = inner

    @property
    def name(self) -> str:  # type: ignore[override]
        return getattr(self.inner, "name", type(self.inner).__name__)

    @property
    def stochastic(self) -> bool:  # type: ignore[override]
        return bool(getattr(self.inner, "stochastic", True))

    @property
    def memoryless(self) -> bool:  # type: ignore[override]
        return bool(getattr(self.inner, "memoryless", False))

    def __getattr__(self, key: str) -> Any:
        if key == "inner":  # not yet set (unpickling): no recursion
            raise AttributeError(key)
        return getattr(self.inner, key)

    def _call(self, method: str, *args: Any) -> Any:
        fn = getattr(self.inner, method)
        cancel = getattr(self.inner, "cancel", None)
        try:
            return call_bounded(f"navigator {self.name!r}: {method}", fn, *args, cancel=cancel)
        except (ForeignFailure, contract.NavigatorContractError):
            raise
        except Exception as exc:  # the navigator's own code: any failure is one line
            raise ForeignFailure(f"navigator {self.name!r}: {method} raised "
                                 f"{type(exc).__name__}: {exc}; fix the navigator") from None

    def initial_state(self, n: int, view: View) -> Any:
        return self._call("initial_state", n, _own_copy(view))

    def reset_state(self, state: Any, index: np.ndarray, view: View) -> Any:
        return self._call("reset_state", state, index.copy(), _own_copy(view))

    def episode_stats(self, state: Any) -> dict[str, np.ndarray]:
        return self._call("episode_stats", state)

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        out = self._call("distribution", _own_copy(view), state)
        if not isinstance(out, tuple) or len(out) != 2:
            raise contract.fail(self, "shape", f"distribution returned {type(out).__name__}, "
                                "not a pair", "return (probs, next_state)")
        probs, state = out
        contract.check_shape(self, probs, len(view.obs))
        rows = probs.astype(np.float64, copy=False)
        if not rows_ok(rows, self.stochastic):
            contract.check_rows(self, rows)
        return rows, state

    def predict(
        self, view: View, state: Any, deterministic: bool, rng: np.random.Generator
    ) -> tuple[np.ndarray, Any]:
        if type(self.inner).predict is Navigator.predict:  # the checked distribution above
            return super().predict(view, state, deterministic, rng)
        out = self._call("predict", _own_copy(view), state, deterministic, rng)
        if not isinstance(out, tuple) or len(out) != 2:
            raise contract.fail(self, "predict", f"predict returned {type(out).__name__}, "
                                "not a pair", "return (moves, next_state)")
        actions, state = out
        n = len(view.obs)
        if not (isinstance(actions, np.ndarray) and actions.shape == (n,)
                and actions.dtype.kind in "iu" and ((actions >= 0) & (actions <= HOVER)).all()):
            contract.check_moves(self, actions, n)
        return actions, state
