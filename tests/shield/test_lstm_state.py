"""A real (untrained) LSTM policy under the shield: its memory follows what was flown."""

import numpy as np
import pytest

th = pytest.importorskip("torch")

from assure.shield import make_shielded  # noqa: E402
from assure.training.policy import PolicyNavigator, build_policy  # noqa: E402
from assure.world.gridbatch import GridBatch  # noqa: E402
from assure.world.sampling import sample_layouts  # noqa: E402


@pytest.mark.parametrize("mode", ["mask", "mask+rta"])
def test_lstm_memory_equals_a_replay_of_the_views_it_was_shown(mode):
    th.manual_seed(0)
    network = {"net_arch": [16], "activation": "tanh", "lstm_hidden_size": 8}
    bare = PolicyNavigator(build_policy("ppo-lstm", network), "lstm")
    nav = make_shielded(bare, mode)
    world = GridBatch(sample_layouts((8, 8), 16, 12, seed=3), max_steps=60)
    view = world.view()
    state = nav.initial_state(len(world), view)
    rng, views = np.random.default_rng(0), []
    while not world.done.all():
        views.append(view)
        actions, state = nav.predict(view, state, False, rng)
        world.step(actions)
        view = world.view()
    replay = bare.initial_state(len(world), views[0])
    for seen in views:
        _, replay = bare.distribution(seen, replay)
    inner = state.inner if mode == "mask" else state.inner.inner
    assert th.equal(inner[0], replay[0]) and th.equal(inner[1], replay[1])
    assert (world.outcome != 2).all()  # no collision
