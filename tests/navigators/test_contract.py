"""check_navigator refuses each way of breaking the navigator contract, with the right line.

Each broken navigator below is a working one with one thing changed, so a refusal points
at that one thing; the working templates must pass, or the refusals would prove nothing.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pytest
import torch as th

from assure.errors import InputError
from assure.navigators.base import Navigator
from assure.navigators.contract import NavigatorContractError, ProbeOptions, check_navigator
from assure.navigators.heuristic import HeuristicNavigator
from assure.navigators.registry import checked, make_navigator
from assure.world.gridbatch import View


class Counter(Navigator):
    """Recurrent, deterministic: its memory is the steps flown; it moves N, E, S, W in turn.

    No episode_stats, so a broken reset_state shows in its probabilities alone.
    """

    name = "counter"
    stochastic = False

    def initial_state(self, n: int, view: View) -> np.ndarray:
        return np.zeros(n, dtype=np.int64)

    def reset_state(self, state: np.ndarray, index: np.ndarray, view: View) -> np.ndarray:
        state = state.copy()
        state[index] = 0
        return state

    def distribution(self, view: View, state: np.ndarray) -> tuple[np.ndarray, Any]:
        probs = np.zeros((len(state), 4))
        probs[np.arange(len(state)), state % 4] = 1.0
        return probs, state + 1


class Tally(HeuristicNavigator):
    """The heuristic, counting its steps per episode in a column its moves do not read."""

    name = "tally"

    def initial_state(self, n: int, view: View) -> np.ndarray:
        return np.zeros(n, dtype=np.int64)

    def reset_state(self, state: np.ndarray, index: np.ndarray, view: View) -> np.ndarray:
        state = state.copy()
        state[index] = 0
        return state

    def episode_stats(self, state: np.ndarray) -> dict[str, np.ndarray]:
        return {"steps_seen": state.copy()}

    def distribution(self, view: View, state: np.ndarray) -> tuple[np.ndarray, Any]:
        return super().distribution(view, state)[0], state + 1


def _edit(base: type[Navigator], name: str, **methods: Callable[..., Any]) -> Navigator:
    """An instance of ``base`` with some methods replaced (one mutation each)."""
    return type(name, (base,), {"name": name, **methods})()


def _heuristic_probs(self: Navigator, view: View, state: Any) -> np.ndarray:
    return HeuristicNavigator.distribution(self, view, state)[0]


def _negative(self, view, state):
    probs = _heuristic_probs(self, view, state)
    probs[:, 3] -= 0.1
    return probs / probs.sum(axis=1, keepdims=True), state


def _shrunk(self, view, state):
    return 0.7 * _heuristic_probs(self, view, state), state


def _five_moves(self, view, state):
    return np.full((len(view.obs), 5), 0.2), state


def _flat(self, view, state):
    return np.full(4, 0.25), state


def _tensor(self, view, state):
    return th.as_tensor(_heuristic_probs(self, view, state)), state


def _nan(self, view, state):
    probs = _heuristic_probs(self, view, state)
    probs[2] = np.nan
    return probs, state


def _crash(self, view, state):
    return 1 / 0


def _clobber(self, state, index, view):
    return np.zeros_like(state)  # every row, not only those at index


def _lazy(self, state, index, view):
    return state  # the rows at index keep their old memory


def _jitter(self, view, state):
    # A generator of its own, unseeded: the same seed no longer gives the same moves.
    return np.random.default_rng().dirichlet(np.ones(4), size=len(view.obs)), state


def _bad_move(self, view, state, deterministic, rng):
    moves, state = HeuristicNavigator.predict(self, view, state, deterministic, rng)
    moves[1] = 7
    return moves, state


MUTANTS = {
    "negative": (lambda: _edit(HeuristicNavigator, "negative", distribution=_negative),
                 "rows", "row 0 has probability -0.", "must be >= 0"),
    "sum-0.7": (lambda: _edit(HeuristicNavigator, "shrunk", distribution=_shrunk),
                "rows", "row 0 sums to 0.7;", "divide it by its sum"),
    "nan": (lambda: _edit(HeuristicNavigator, "nan", distribution=_nan),
            "rows", "row 2 holds [nan, nan, nan, nan]", "finite"),
    "one-hot-lie": (lambda: _edit(HeuristicNavigator, "liar", stochastic=False),
                    "rows", "not one-hot, under stochastic = False", "set stochastic = True"),
    "shape-5": (lambda: _edit(HeuristicNavigator, "five", distribution=_five_moves),
                "shape", "shape (8, 5) for 8 views", "shape (8, 4)"),
    "shape-flat": (lambda: _edit(HeuristicNavigator, "flat", distribution=_flat),
                   "shape", "shape (4,) for 8 views", "one row (N, E, S, W) per view"),
    "tensor": (lambda: _edit(HeuristicNavigator, "tensor", distribution=_tensor),
               "shape", "probabilities are a Tensor", ".numpy()"),
    "crash": (lambda: _edit(HeuristicNavigator, "crash", distribution=_crash),
              "shape", "distribution raised ZeroDivisionError: division by zero",
              "make distribution run on a batch of 8 views"),
    "bad-move": (lambda: _edit(HeuristicNavigator, "bad-move", predict=_bad_move),
                 "predict", "row 1 moves 7", "0..3 (N, E, S, W), 4 (halt) or 5 (hover)"),
    "reset-clobbers": (lambda: _edit(Counter, "clobber", reset_state=_clobber),
                       "reset_state", "row 1 (not in index) gives [1., 0., 0., 0.] instead "
                       "of [0., 0., 0., 1.]", "leave the others' memory as it was"),
    "reset-lazy": (lambda: _edit(Counter, "lazy", reset_state=_lazy), "reset_state",
                   "row 0 gives [0., 0., 0., 1.] where a fresh initial_state gives [1., 0., "
                   "0., 0.]", "the memory initial_state would"),
    "reset-clobbers-stats": (lambda: _edit(Tally, "tally-clobber", reset_state=_clobber),
                             "reset_state", "episode_stats column 'steps_seen' differs on "
                             "rows [1, 3, 5, 7]", "leave the others' memory as it was"),
    "unseeded": (lambda: _edit(HeuristicNavigator, "jitter", distribution=_jitter),
                 "same seed, same moves", "two rollouts from seed 0 moved",
                 "only from the rng given to predict"),
}


@pytest.mark.parametrize("navigator", [HeuristicNavigator(), Counter(), Tally()],
                         ids=lambda nav: nav.name)
def test_the_templates_of_the_mutants_keep_the_contract(navigator: Navigator) -> None:
    check_navigator(navigator)
    assert checked(navigator).inner is navigator  # behind the per-call guard


@pytest.mark.parametrize("mutant", MUTANTS)
def test_a_broken_navigator_is_refused_naming_it_the_property_and_the_fix(mutant: str) -> None:
    make, prop, detail, fix = MUTANTS[mutant]
    navigator = make()
    with pytest.raises(NavigatorContractError) as caught:
        check_navigator(navigator)
    message = str(caught.value)
    assert message.startswith(f"navigator {navigator.name!r} breaks the contract ({prop}): ")
    assert detail in message and fix in message
    assert "\n" not in message and caught.value.exit_code == 2
    assert isinstance(caught.value, InputError)


def test_longer_probes_still_pass_a_good_recurrent_navigator() -> None:
    check_navigator(Counter(), ProbeOptions(n_warm=9, n_after=9, n_steps=30, seed=5))


def test_a_policy_folder_that_breaks_the_contract_is_refused_at_load(
    mlp_policy, monkeypatch: pytest.MonkeyPatch, run_cli
) -> None:
    make_navigator(str(mlp_policy))  # the real one loads
    broken = MUTANTS["sum-0.7"][0]()
    monkeypatch.setattr("assure.training.artifact.load_navigator", lambda path: broken)
    with pytest.raises(NavigatorContractError, match=r"\(rows\): row 0 sums to 0.7"):
        make_navigator(str(mlp_policy))
    res = run_cli("evaluate", "--navigator", str(mlp_policy), "--size", "8", "--obstacles", "2",
                  "--episodes", "4", "--json")
    assert res.code == 2 and res.out == ""
    assert res.err.startswith("assure: error: navigator 'shrunk' breaks the contract (rows)")
    assert res.err.count("\n") == 1


def _clear_every_row(state: Any, index: np.ndarray, view: View) -> Any:
    return th.zeros_like(state[0]), th.zeros_like(state[1])


def _clear_no_row(state: Any, index: np.ndarray, view: View) -> Any:
    return state


@pytest.mark.parametrize(("reset", "where"), [(_clear_every_row, r"\(not in index\) gives"),
                                              (_clear_no_row, "where a fresh initial_state")])
def test_a_real_lstm_with_a_broken_reset_is_refused(lstm_policy, reset, where: str) -> None:
    """The tolerances let a real LSTM pass, and still see its reset clear too much or nothing."""
    navigator = make_navigator(str(lstm_policy))  # passes the check at load
    navigator.reset_state = reset
    with pytest.raises(NavigatorContractError, match=rf"\(reset_state\): .*{where}"):
        check_navigator(navigator)
