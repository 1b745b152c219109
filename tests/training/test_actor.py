"""The bare-kernel forward pass: the SB3 modules' probabilities and memory, bit for bit,
whichever rows are computed; the navigator computes the running rows only."""

from pathlib import Path

import numpy as np
import pytest

th = pytest.importorskip("torch")

from assure.navigators.base import choose  # noqa: E402
from assure.training.actor import MIN_ROWS, rows_for  # noqa: E402
from assure.training.artifact import load_policy  # noqa: E402
from assure.training.policy import PolicyNavigator  # noqa: E402
from assure.world.gridbatch import GridBatch  # noqa: E402
from assure.world.sampling import sample_layouts  # noqa: E402

SHIPPED = Path(__file__).resolve().parents[2] / "policies"


def _modules(policy, obs: np.ndarray, state):
    """What PolicyNavigator computed before: the SB3 modules on every row."""
    with th.no_grad():
        x = policy.extract_features(th.as_tensor(obs), policy.pi_features_extractor)
        if state is not None:
            out, state = policy.lstm_actor(x.unsqueeze(0), state)
            x = out.squeeze(0)
        logits = policy.action_net(policy.mlp_extractor.forward_actor(x))
        return th.softmax(logits, dim=-1).double().numpy(), state


@pytest.mark.parametrize("name", ["ppo-lstm-16", "ppo"])
def test_running_rows_are_the_modules_own_bit_for_bit(name: str) -> None:
    """Over a rollout that loses episodes step by step (down to one), every running row's
    probabilities and memory equal the modules' on the full batch, exactly."""
    policy, _ = load_policy(SHIPPED / name)
    nav = PolicyNavigator(policy, name)
    world = GridBatch(sample_layouts((16, 16), 60, 40, seed=5), max_steps=200)
    view = world.view()
    mine, theirs = nav.initial_state(40, view), nav.initial_state(40, view)
    rng, sizes = np.random.default_rng(1), set()
    while not world.done.all():
        live = view.active
        sizes.add(int(live.sum()))
        expected, theirs = _modules(policy, view.obs, theirs)
        probs, mine = nav.distribution(view, mine)
        assert np.array_equal(probs[live], expected[live])
        assert (probs[~live] == 0).all()  # a finished episode's row: halt, never flown
        if nav.recurrent:
            assert th.equal(mine[0][:, live], theirs[0][:, live])
            assert th.equal(mine[1][:, live], theirs[1][:, live])
        world.step(choose(probs, False, rng))
        view = world.view()
    assert max(sizes) == 40 and min(sizes) < 10  # full batches and shrunken ones


@pytest.mark.parametrize("name", ["ppo-lstm-16", "ppo"])
def test_any_few_running_rows_are_the_modules_own(name: str) -> None:
    """1 to 9 running rows (the padded sizes, below MIN_ROWS included), on a random memory:
    the same bits as the modules on the whole batch of 64."""
    policy, _ = load_policy(SHIPPED / name)
    nav = PolicyNavigator(policy, name)
    view = GridBatch(sample_layouts((16, 16), 60, 64, seed=6)).view()
    rng = np.random.default_rng(2)
    state = None
    if nav.recurrent:
        state = tuple(th.from_numpy(rng.normal(0, 0.5, (1, 64, 64)).astype(np.float32))
                      for _ in range(2))
    expected, after = _modules(policy, view.obs, state)
    for m in range(1, 10):
        active = np.zeros(64, dtype=bool)
        active[rng.choice(64, m, replace=False)] = True
        mine = None if state is None else (state[0].clone(), state[1].clone())
        probs, mine = nav.distribution(type(view)(view.obs, view.position, view.goal,
                                                  view.size, active), mine)
        assert np.array_equal(probs[active], expected[active]), m
        if mine is not None:
            assert th.equal(mine[0][:, active], after[0][:, active]), m


def test_finished_rows_keep_their_memory() -> None:
    policy, _ = load_policy(SHIPPED / "ppo-lstm-16")
    nav = PolicyNavigator(policy, "lstm")
    world = GridBatch(sample_layouts((8, 8), 4, 6, seed=2))
    view = world.view()
    _, state = nav.distribution(view, nav.initial_state(6, view))
    before = state[0].clone(), state[1].clone()
    active = np.array([True, False, True, False, False, False])
    view = type(view)(view.obs, view.position, view.goal, view.size, active)
    _, state = nav.distribution(view, state)
    assert th.equal(state[0][:, ~active], before[0][:, ~active])
    assert not th.equal(state[0][:, active], before[0][:, active])


def test_rows_for_pads_to_a_power_of_two_of_at_least_min_rows() -> None:
    active = np.zeros(100, dtype=bool)
    active[[3, 50]] = True
    rows = rows_for(active)
    assert len(rows) == MIN_ROWS and {3, 50} <= set(rows.tolist())
    assert (np.diff(rows) > 0).all()  # in batch order
    active[:9] = True
    assert len(rows_for(active)) == 16
    small = np.array([False, True, False])
    assert rows_for(small).tolist() == [0, 1, 2]  # never more rows than the batch
    assert rows_for(np.zeros(5, dtype=bool)).size == 0  # nothing to compute
