"""check_navigator: the navigator contract, checked on a few small batches at every load.

In the spirit of SB3's ``check_env``: one public check made of small ``_check_*`` helpers,
each refusing with a :class:`NavigatorContractError` whose one line names the navigator,
the property it breaks, the bad value and the fix. The properties
(:class:`~assure.navigators.base.Navigator` states them):

- ``shape``: ``distribution(view, state)`` returns ``(probs, next_state)`` with ``probs`` a
  numpy array of shape (B, 4), one row per view;
- ``rows``: every row finite, non-negative and summing to 1 (a move) or all zero (halt);
  one-hot or zero where the navigator declares ``stochastic = False``;
- ``predict``: one move per view, 0..3 (N, E, S, W) or HALT;
- ``same seed, same moves``: two rollouts of ``predict`` from one seed choose the same
  moves and end with the same ``episode_stats``;
- ``reset_state``: the rows it is given start afresh (as from ``initial_state``) and every
  other row keeps its memory: their probabilities and ``episode_stats`` are unchanged.

Memory is opaque, so it is judged by what it changes: the probabilities, moves and
per-episode columns of the rows it belongs to. The probe is eight 8x8 layouts (one drone
boxed in, one next to its goal) flown for a few steps.

Example:
    >>> from assure.navigators.heuristic import HeuristicNavigator
    >>> check_navigator(HeuristicNavigator())  # keeps the contract: returns None
    >>> class Leaky(HeuristicNavigator):
    ...     def distribution(self, view, state):
    ...         probs, state = super().distribution(view, state)
    ...         return 0.7 * probs, state
    >>> try:
    ...     check_navigator(Leaky())
    ... except NavigatorContractError as exc:
    ...     print(exc)
    navigator 'heuristic' breaks the contract (rows): row 0 sums to 0.7; ...
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np

from assure.errors import InputError
from assure.navigators.base import Navigator, choose_with
from assure.navigators.bound import ForeignFailure
from assure.world.actions import ACTION_NAMES, HALT, HOVER
from assure.world.batch import LayoutBatch
from assure.world.gridbatch import GridBatch, View
from assure.world.sampling import sample_layouts

PROBE_SIZE = (8, 8)
"""Grid of the probe: small, so per-cell memory (planner, shield memory) costs little."""
SUM_TOLERANCE = 1e-6
"""How far from 1 a row may sum: a float32 softmax read as float64 is within ~1e-7."""
SAME_TOLERANCE = 1e-9
"""How far two probabilities may differ and still count as the same."""
KEEP_FIX = "reset only the rows at index and leave the others' memory as it was"
RESTART_FIX = "give the rows at index the memory initial_state would"


class NavigatorContractError(InputError):
    """A navigator that breaks the navigator contract (exit code 2, like any bad input)."""


@dataclass(frozen=True)
class ProbeOptions:
    """How long the checker flies (more steps: more coverage, more time)."""

    n_warm: int = 3
    """Steps flown before ``reset_state`` is tried, so every row has memory to lose."""
    n_after: int = 3
    """Steps compared after ``reset_state``."""
    n_steps: int = 6
    """Steps of each of the two same-seed rollouts."""
    seed: int = 0
    """Seed of the rollouts' random numbers."""


def check_navigator(navigator: Navigator, options: ProbeOptions | None = None) -> None:
    """Refuse ``navigator`` with a NavigatorContractError if it breaks the contract.

    About 40 calls on batches of eight views: 2-30 ms for a baseline under any shield mode,
    5 ms for a PPO policy, 25 ms for a PPO-LSTM one (2 shared cores), so loaders run it
    on every load (:func:`assure.navigators.registry.checked`).
    """
    opt = options or ProbeOptions()
    layouts = probe_layouts()
    _check_first_step(navigator, layouts)
    # Before reset_state: its check compares copies, which only a deterministic one can pass.
    _check_same_seed(navigator, layouts, opt)
    _check_reset(navigator, layouts, opt)


@cache
def probe_layouts() -> LayoutBatch:
    """Six random 8x8 layouts, then a drone boxed in at a corner and one next to its goal."""
    random = sample_layouts(PROBE_SIZE, 12, 6, seed=20261215)
    special = np.zeros((2, *PROBE_SIZE), dtype=bool)
    special[0, 1, 0] = special[0, 0, 1] = True
    blocked = np.concatenate([random.blocked, special])
    start = np.concatenate([random.start, [[0, 0], [3, 3]]])
    goal = np.concatenate([random.goal, [[7, 7], [4, 3]]])
    return LayoutBatch(blocked, start, goal, (*random.labels, "boxed-in", "next-to-goal"))


def _check_first_step(navigator: Navigator, layouts: LayoutBatch) -> None:
    """Shape and rows on the first views of fresh episodes."""
    world = GridBatch(layouts)
    _distribution(navigator, world.view(), _initial(navigator, world, "shape"))


def _check_reset(navigator: Navigator, layouts: LayoutBatch, opt: ProbeOptions) -> None:
    """Restart every other row mid-flight and compare with an untouched and a fresh copy."""
    world = GridBatch(layouts)
    state = _initial(navigator, world, "reset_state")
    rng = np.random.default_rng(opt.seed)
    for _ in range(opt.n_warm):
        state = _fly(navigator, world, state, rng, "reset_state")
    view = world.view()
    index, kept = np.arange(0, len(world), 2), np.arange(1, len(world), 2)
    untouched, fresh = copy.deepcopy(state), _initial(navigator, world, "reset_state")
    restarted = _call(navigator, "reset_state", "reset_state", state, index, view)
    for _ in range(opt.n_after):
        _check_reset_stats(navigator, restarted, untouched, fresh, index, kept)
        p_restarted, restarted = _distribution(navigator, view, restarted)
        p_untouched, untouched = _distribution(navigator, view, untouched)
        p_fresh, fresh = _distribution(navigator, view, fresh)
        _check_kept_rows(navigator, p_restarted, p_untouched, index, kept)
        _check_restarted_rows(navigator, p_restarted, p_fresh, index)
        world.step(choose_with(p_untouched, True, np.zeros(len(world))))
        view = world.view()


def _check_same_seed(navigator: Navigator, layouts: LayoutBatch, opt: ProbeOptions) -> None:
    """Two rollouts of ``predict`` from one seed: the same moves and the same stats."""
    moves_a, stats_a = _rollout(navigator, layouts, opt)
    moves_b, stats_b = _rollout(navigator, layouts, opt)
    differ = np.argwhere(moves_a != moves_b)
    prop = "same seed, same moves"
    fix = ("draw random numbers only from the rng given to predict, and keep per-episode "
           "memory in the state, not on the navigator")
    if differ.size:
        t, row = differ[0]
        raise fail(navigator, prop, f"two rollouts from seed {opt.seed} moved "
                    f"{moves_a[t, row]} then {moves_b[t, row]} at step {t}, row {row}", fix)
    key = _first_difference(stats_a, stats_b, np.arange(len(layouts)))
    if key is not None:
        raise fail(navigator, prop, f"two rollouts from seed {opt.seed} end with "
                    f"different episode_stats column {key!r}", fix)


def _rollout(
    navigator: Navigator, layouts: LayoutBatch, opt: ProbeOptions
) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """The moves (steps, B) of one sampled rollout, and its episode_stats."""
    world = GridBatch(layouts)
    state = _initial(navigator, world, "same seed, same moves")
    rng, moves = np.random.default_rng(opt.seed), []
    for _ in range(opt.n_steps):
        view = world.view()
        actions, state = _predict(navigator, view, state, rng, "same seed, same moves")
        moves.append(actions)
        world.step(actions)
    return np.stack(moves), _stats(navigator, state, "same seed, same moves")


def _initial(navigator: Navigator, world: GridBatch, prop: str) -> Any:
    return _call(navigator, prop, "initial_state", len(world), world.view())


def _fly(
    navigator: Navigator, world: GridBatch, state: Any, rng: np.random.Generator, prop: str
) -> Any:
    """One sampled step of ``world`` by ``predict`` (as the evaluator flies it)."""
    actions, state = _predict(navigator, world.view(), state, rng, prop)
    world.step(actions)
    return state


def _distribution(navigator: Navigator, view: View, state: Any) -> tuple[np.ndarray, Any]:
    """``navigator.distribution``, its output checked for shape and rows."""
    out = _call(navigator, "shape", "distribution", view, state)
    if not isinstance(out, tuple) or len(out) != 2:
        raise fail(navigator, "shape", f"distribution returned {type(out).__name__}, "
                    "not a pair", "return (probs, next_state)")
    probs, state = out
    check_shape(navigator, probs, len(view.obs))
    check_rows(navigator, probs)
    return probs, state


def check_shape(navigator: Navigator, probs: Any, n: int) -> None:
    if not isinstance(probs, np.ndarray):
        raise fail(navigator, "shape", f"probabilities are a {type(probs).__name__}",
                    "return a numpy array (a tensor's .numpy())")
    if probs.shape != (n, 4):
        raise fail(navigator, "shape", f"probabilities have shape {probs.shape} for {n} "
                    "views", f"return one row (N, E, S, W) per view: shape ({n}, 4)")
    if probs.dtype.kind not in "fiu":
        raise fail(navigator, "shape", f"probabilities have dtype {probs.dtype}",
                    "return real numbers (float64)")


def check_rows(navigator: Navigator, probs: np.ndarray) -> None:
    rows = probs.astype(np.float64)
    for bad, detail, fix in _row_rules(navigator, rows):
        if bad.any():
            r = int(np.flatnonzero(bad)[0])
            raise fail(navigator, "rows", f"row {r} {detail(rows[r])}", fix)


def _row_rules(navigator: Navigator, rows: np.ndarray) -> list[tuple[np.ndarray, Any, str]]:
    """(rows that break it, what a bad row shows, the fix) for each rule on the rows."""
    sums = rows.sum(axis=1)
    rules = [
        (~np.isfinite(rows).all(axis=1), lambda row: f"holds {_fmt(row)}",
         "return finite probabilities"),
        ((rows < 0).any(axis=1), _negative,
         "probabilities must be >= 0 (take a softmax of logits, or clip)"),
        (~(np.abs(sums - 1) <= SUM_TOLERANCE) & ~(rows == 0).all(axis=1),
         lambda row: f"sums to {row.sum():.6g}",
         "a row must sum to 1 (a move) or be all zero (halt): divide it by its sum"),
    ]
    if not getattr(navigator, "stochastic", True):
        # The declaration is a claim about every row: one that can be checked, is.
        rules.append(((rows > 0).sum(axis=1) > 1,
                      lambda row: f"is {_fmt(row)}, not one-hot, under stochastic = False",
                      "set stochastic = True, or make every row one-hot or zero"))
    return rules


def _negative(row: np.ndarray) -> str:
    k = int(np.argmin(row))
    return f"has probability {row[k]:.3g} for {ACTION_NAMES[k]}"


def _predict(
    navigator: Navigator, view: View, state: Any, rng: np.random.Generator, prop: str
) -> tuple[np.ndarray, Any]:
    """``navigator.predict`` (sampled), its moves checked."""
    out = _call(navigator, prop, "predict", view, state, False, rng)
    if not isinstance(out, tuple) or len(out) != 2:
        raise fail(navigator, "predict", f"predict returned {type(out).__name__}, not a "
                    "pair", "return (moves, next_state)")
    actions, state = out
    check_moves(navigator, actions, len(view.obs))
    return actions, state


def check_moves(navigator: Navigator, actions: Any, n: int) -> None:
    """One move per view, each 0..3, HALT or HOVER."""
    if not isinstance(actions, np.ndarray) or actions.shape != (n,):
        shape = getattr(actions, "shape", type(actions).__name__)
        raise fail(navigator, "predict", f"moves are {shape} for {n} views",
                   f"return one move per view: a numpy array of shape ({n},)")
    bad = ~np.isin(actions, np.arange(HOVER + 1))
    if bad.any():
        r = int(np.flatnonzero(bad)[0])
        raise fail(navigator, "predict", f"row {r} moves {actions[r].tolist()!r}",
                   f"moves are 0..3 (N, E, S, W), {HALT} (halt) or {HOVER} (hover)")


def _check_kept_rows(
    navigator: Navigator, got: np.ndarray, untouched: np.ndarray, index: np.ndarray,
    kept: np.ndarray,
) -> None:
    """Rows not at ``index`` give what they gave without the reset."""
    r = _first_gap(got, untouched, kept)
    if r is not None:
        raise fail(navigator, "reset_state", f"after reset_state(state, index="
                    f"{index.tolist()}), row {r} (not in index) gives {_fmt(got[r])} instead "
                    f"of {_fmt(untouched[r])}", KEEP_FIX)


def _check_restarted_rows(
    navigator: Navigator, got: np.ndarray, fresh: np.ndarray, index: np.ndarray
) -> None:
    """Rows at ``index`` give what a fresh ``initial_state`` gives."""
    r = _first_gap(got, fresh, index)
    if r is not None:
        raise fail(navigator, "reset_state", f"after reset_state(state, index="
                    f"{index.tolist()}), row {r} gives {_fmt(got[r])} where a fresh "
                    f"initial_state gives {_fmt(fresh[r])}", RESTART_FIX)


def _first_gap(a: np.ndarray, b: np.ndarray, rows: np.ndarray) -> int | None:
    """The first of ``rows`` where ``a`` and ``b`` differ by more than SAME_TOLERANCE."""
    gap = np.abs(a[rows] - b[rows]).max(axis=1) > SAME_TOLERANCE
    return int(rows[np.flatnonzero(gap)[0]]) if gap.any() else None


def _check_reset_stats(
    navigator: Navigator, restarted: Any, untouched: Any, fresh: Any, index: np.ndarray,
    kept: np.ndarray,
) -> None:
    """episode_stats: restarted rows as fresh ones, the other rows as they were."""
    got = _stats(navigator, restarted, "reset_state")
    for want, rows, fix in (
        (_stats(navigator, untouched, "reset_state"), kept, KEEP_FIX),
        (_stats(navigator, fresh, "reset_state"), index, RESTART_FIX),
    ):
        key = _first_difference(got, want, rows)
        if key is not None:
            raise fail(navigator, "reset_state", f"after reset_state(state, "
                        f"index={index.tolist()}), episode_stats column {key!r} differs on "
                        f"rows {rows.tolist()}", fix)


def _stats(navigator: Navigator, state: Any, prop: str) -> dict[str, np.ndarray]:
    stats = _call(navigator, prop, "episode_stats", state)
    if not isinstance(stats, dict):
        raise fail(navigator, prop, f"episode_stats returned {type(stats).__name__}",
                    "return a dict of per-episode columns ({} for none)")
    # A copy: a wrapper's stats may be views into its live memory.
    return copy.deepcopy(stats)


def _first_difference(
    a: dict[str, np.ndarray], b: dict[str, np.ndarray], rows: np.ndarray
) -> str | None:
    """The first episode_stats column whose values on ``rows`` differ (or that one lacks)."""
    for key in sorted(set(a) | set(b)):
        if key not in a or key not in b:
            return key
        left, right = np.asarray(a[key], dtype=object), np.asarray(b[key], dtype=object)
        if left.shape != right.shape or left[rows].tolist() != right[rows].tolist():
            return key
    return None


def _call(navigator: Navigator, prop: str, method: str, *args: Any) -> Any:
    """``navigator.method(*args)``; whatever it raises becomes a one-line refusal."""
    try:
        return getattr(navigator, method)(*args)
    except (NavigatorContractError, ForeignFailure):
        raise  # already one line naming the navigator (the guard's per-call checks)
    except Exception as exc:  # the navigator's own code: any failure breaks the contract
        raise fail(navigator, prop, f"{method} raised {type(exc).__name__}: {exc}",
                    f"make {method} run on a batch of {len(probe_layouts())} views of an "
                    f"{PROBE_SIZE[0]}x{PROBE_SIZE[1]} grid") from exc


def fail(navigator: Navigator, prop: str, detail: str, fix: str) -> NavigatorContractError:
    name = getattr(navigator, "name", type(navigator).__name__)
    message = f"navigator {name!r} breaks the contract ({prop}): {detail}; {fix}"
    return NavigatorContractError(" ".join(message.split()))


def _fmt(row: np.ndarray) -> str:
    return np.array2string(np.asarray(row, dtype=np.float64), precision=3, separator=", ")
