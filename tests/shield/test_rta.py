import numpy as np
import pytest
from shield_helpers import RecordingOscillator

from assure.errors import InputError
from assure.evaluation.runner import evaluate_config, run_batch
from assure.navigators.registry import make_navigator
from assure.shield import RTAOptions, RuntimeAssuredNavigator, ShieldedNavigator, make_shielded
from assure.world.batch import LayoutBatch
from assure.world.gridbatch import GridBatch
from assure.world.layout import Layout


def _fly(nav, layouts, max_steps=200):
    """Step by hand, recording each step's view positions and who had control."""
    world = GridBatch(LayoutBatch.from_layouts(layouts), max_steps=max_steps)
    view = world.view()
    state = nav.initial_state(len(world), view)
    rng = np.random.default_rng(0)
    positions, control = [], []
    while not world.done.all():
        positions.append(view.position.copy())
        actions, state = nav.predict(view, state, True, rng)
        control.append(state.own.in_fallback.copy() if hasattr(state.own, "in_fallback")
                       else state.inner.own.in_fallback.copy())
        world.step(actions)
        view = world.view()
    return world, state, positions, np.array(control)


def test_rta_takes_over_hands_back_and_finally_keeps_control():
    options = RTAOptions(window=50, max_visits=3, min_fallback=2, max_fallback=10, max_takeovers=3)
    nav = RuntimeAssuredNavigator(RecordingOscillator(), options)
    lay = Layout.create([20, 3], [], (0, 1), (19, 1))
    world, state, _, control = _fly(nav, [lay])
    flips = np.flatnonzero(np.diff(control[:, 0].astype(int)))
    # navigator -> fallback -> navigator -> fallback -> navigator -> fallback (latched)
    assert len(flips) == 5 and control[-1, 0]
    assert world.outcome[0] == 1  # success: the oscillator alone never gets there
    stats = nav.episode_stats(state)
    assert stats["rta_takeovers"].tolist() == [3]
    assert 0 < stats["fallback_steps"][0] < world.steps[0]


def test_oscillator_alone_times_out():
    lay = Layout.create([20, 3], [], (0, 1), (19, 1))
    cols = run_batch(RecordingOscillator(), LayoutBatch.from_layouts([lay]), max_steps=100)
    assert cols["outcome"].tolist() == ["timeout"]


def test_recurrent_state_advanced_once_per_step_on_the_given_view():
    options = RTAOptions(window=50, max_visits=3, min_fallback=2, max_fallback=10)
    lays = [
        Layout.create([20, 3], [], (0, 1), (19, 1)),
        Layout.create([20, 3], [(5, 0)], (0, 0), (2, 2)),
    ]
    nav = ShieldedNavigator(RuntimeAssuredNavigator(RecordingOscillator(), options))
    _, state, positions, _ = _fly(nav, lays)
    seen = state.inner.inner  # the oscillator's memory: one entry per step
    assert len(seen) == len(positions)
    assert all((a == b).all() for a, b in zip(seen, positions, strict=True))


def test_heuristic_with_rta_solves_every_solvable_layout():
    result = evaluate_config(make_shielded(make_navigator("heuristic"), "mask+rta"), 16, 64, 60, 4)
    c = result.columns
    solvable = c["optimal"] >= 0
    assert (c["outcome"][solvable] == "success").all()
    assert (c["outcome"] != "collision").all()
    assert c["fallback_steps"].sum() > 0


def test_rta_options_are_checked():
    with pytest.raises(InputError, match="window=0"):
        RTAOptions(window=0)
    with pytest.raises(InputError, match="min_fallback=9 exceeds"):
        RTAOptions(min_fallback=9, max_fallback=8)


def test_reset_state_forgets_a_restarted_episode_only():
    options = RTAOptions(window=50, max_visits=3, min_fallback=2, max_fallback=10)
    nav = ShieldedNavigator(RuntimeAssuredNavigator(RecordingOscillator(), options))
    lay = Layout.create([20, 3], [], (0, 1), (19, 1))
    world, state, _, _ = _fly(nav, [lay, lay])
    view = world.view()
    before = nav.episode_stats(state)
    state = nav.reset_state(state, np.array([0]), view)
    after = nav.episode_stats(state)
    assert before["rta_takeovers"].tolist() == [3, 3]
    assert after["rta_takeovers"].tolist() == [0, 3]
    assert after["fallback_steps"][0] == 0 and after["fallback_steps"][1] > 0
    assert not state.inner.own.planner.known[0].any()
