"""The ``track`` inputs (assure.training.track): the drone's own GPS track beside the paper's six.

The same five numbers must reach the policy in training (TrackVecEnv, true positions) and
in flight (PolicyNavigator, the View's position), a warm start must leave the policy flying
as before, and a folder must not claim inputs its network does not read.
"""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest
import torch as th

from assure.errors import InputError, IntegrityError
from assure.navigators.registry import checked
from assure.training.artifact import load_navigator, load_policy
from assure.training.config import Lesson, parse_curriculum
from assure.training.loop import TrainOptions, build_model, network_dict, train
from assure.training.policy import PolicyNavigator, build_policy
from assure.training.policy_folder import write_artifact
from assure.training.track import Track, tracked
from assure.training.warm_start import load_start, widened
from assure.world.actions import MOVES
from assure.world.batch import LayoutBatch
from assure.world.gridbatch import GridBatch
from assure.world.sampling import LayoutStream, SamplerSpec
from assure.world.vecenv import GridVecEnv

NET = {"net_arch": [16, 16], "activation": "tanh", "lstm_hidden_size": 8}


def _expected(path: list[np.ndarray], goal: np.ndarray, size: int) -> np.ndarray:
    """The five inputs after flying ``path`` (its last cell is where the drone is), by
    their definition."""
    here = path[-1]
    out = []
    for move in MOVES:
        cell = here + move
        inside = (0 <= cell).all() and (cell < size).all()
        visits = sum(bool((p == cell).all()) for p in path) if inside else 0
        out.append(min(visits, 3) / 3)
    dist = [int(np.abs(goal - p).sum()) for p in path]
    best_at = int(np.argmin(dist))  # the first time the best distance was reached
    out.append(min(len(path) - 1 - best_at, 24) / 24)
    return np.array(out, dtype=np.float32)


def test_track_features_follow_their_definition():
    rng = np.random.default_rng(4)
    n, size = 6, 5
    pos = rng.integers(0, size, (n, 2))
    goal = rng.integers(0, size, (n, 2))
    track = Track(n, (size, size))
    track.start(np.arange(n), pos, goal)
    paths = [[p.copy()] for p in pos]
    track.visit(pos, goal, np.ones(n, bool))  # a navigator's first view: no move yet
    for _ in range(40):
        pos = np.clip(pos + MOVES[rng.integers(0, 4, n)], 0, size - 1)
        track.visit(pos, goal, np.ones(n, bool))
        for i in range(n):
            paths[i].append(pos[i].copy())
        got = track.features(pos)
        want = np.stack([_expected(paths[i], goal[i], size) for i in range(n)])
        np.testing.assert_allclose(got, want, atol=1e-7)


def test_training_and_flight_see_the_same_inputs():
    """The VecEnv's observations equal what a tracked navigator computes from its views."""
    env = tracked(GridVecEnv)(4, (8, 8), 10, seed=2, max_steps=30)
    assert env.observation_space.shape == (11,)
    obs = env.reset()
    track = Track(4, (8, 8))
    world = env.world
    track.start(np.arange(4), world.pos, world.goal)
    rng = np.random.default_rng(0)
    for _ in range(60):
        view = world.view()
        track.visit(view.position, view.goal, np.ones(4, bool))
        np.testing.assert_array_equal(obs[:, 6:], track.features(view.position))
        obs, _, done, infos = env.step(rng.integers(0, 4, 4))
        ended = np.flatnonzero(done)
        for i in ended:
            assert infos[i]["terminal_observation"].shape == (11,)
        if ended.size:
            track.start(ended, world.pos, world.goal)
            track.pending[ended] = True


def _tracked_net() -> dict:
    return {**NET, "inputs": ["track"]}


def test_a_widened_start_flies_as_the_policy_it_came_from():
    th.manual_seed(0)
    old = build_policy("ppo-lstm", NET)
    new = build_policy("ppo-lstm", _tracked_net())
    new.load_state_dict(widened(old.state_dict(), new.state_dict()), strict=True)
    a, b = PolicyNavigator(old, "a"), PolicyNavigator(new, "b")
    assert b.tracked and not a.tracked
    layouts = LayoutStream(SamplerSpec((8, 8), 12, 5)).take(16)
    wa, wb = GridBatch(layouts), GridBatch(layouts)
    sa, sb = a.initial_state(16, wa.view()), b.initial_state(16, wb.view())
    for _ in range(20):
        pa, sa = a.distribution(wa.view(), sa)
        pb, sb = b.distribution(wb.view(), sb)
        np.testing.assert_array_equal(pa, pb)
        move = pa.argmax(axis=1)
        wa.step(move)
        wb.step(move)


def test_widened_refuses_nothing_but_gives_the_new_columns_zero():
    old = build_policy("ppo", {"net_arch": [8], "activation": "tanh"})
    new = build_policy("ppo", {"net_arch": [8], "activation": "tanh", "inputs": ["track"]})
    out = widened(old.state_dict(), new.state_dict())
    first = "mlp_extractor.policy_net.0.weight"
    assert out[first].shape == (8, 11)
    assert th.equal(out[first][:, :6], old.state_dict()[first])
    assert not out[first][:, 6:].any()


def test_a_tracked_folder_loads_keeps_the_contract_and_trains_on(
        lstm_policy, tiny_curriculum, tmp_path):
    short = dataclasses.replace(
        tiny_curriculum, lessons=(Lesson((8, 8), 2, 512, max_steps=60, stuck_ends=True),),
        network=dataclasses.replace(tiny_curriculum.network, inputs=("track",)))
    options = TrainOptions("ppo-lstm", short, memory=4, seed=11, init_from=str(lstm_policy))
    manifest = write_artifact(tmp_path / "trk", train(options), options, "tests",
                              eval_episodes=0)
    assert manifest["observation"]["shape"] == [11]
    assert manifest["network"]["inputs"] == ["track"]
    nav = load_navigator(tmp_path / "trk")
    assert nav.tracked
    checked(nav)  # the navigator contract: shapes, reset_state, same seed, same moves


def test_the_start_model_differs_from_a_fresh_one_only_by_its_zero_columns(
        lstm_policy, tiny_curriculum):
    net = dataclasses.replace(tiny_curriculum.network, inputs=("track",))
    cur = dataclasses.replace(tiny_curriculum, network=net)
    options = TrainOptions("ppo-lstm", cur, memory=4, seed=11, init_from=str(lstm_policy))
    env = tracked(GridVecEnv)(8, (8, 8), 2, seed=5, max_steps=60)
    model = build_model(options, env)
    load_start(model, lstm_policy, options.algo, network_dict(options))
    parent, _ = load_policy(lstm_policy)
    loaded = model.policy.state_dict()
    for key, value in parent.state_dict().items():
        assert th.equal(loaded[key][..., : value.shape[-1]], value), key


def _rewrite(folder: Path, change) -> None:
    path = folder / "manifest.json"
    manifest = json.loads(path.read_text())
    change(manifest)
    path.write_text(json.dumps(manifest))


@pytest.mark.parametrize("change", [
    lambda m: m["network"].update(inputs=["track"]),  # claims inputs, shape still [6]
    lambda m: (m["network"].update(inputs=["compass"]),
               m["observation"].update(shape=[11])),  # an input no one defines
    lambda m: m["observation"].update(shape=[11]),  # a wider shape, no inputs named
])
def test_a_manifest_must_name_the_inputs_its_shape_has(lstm_policy, tmp_path, change):
    import shutil

    folder = tmp_path / "p"
    shutil.copytree(lstm_policy, folder)
    _rewrite(folder, change)
    with pytest.raises(IntegrityError, match="manifest.json"):
        load_policy(folder)


def test_a_curriculum_names_known_inputs_only():
    data = {"lessons": [{"size": [8, 8], "n_obstacles": 2, "steps": 100}],
            "network": {"inputs": ["compass"]}}
    with pytest.raises(InputError, match=r"cur\.yaml: network.*compass"):
        parse_curriculum(data, "cur.yaml")
    data["network"] = {"inputs": "track"}
    with pytest.raises(InputError, match=r"cur\.yaml: network\.inputs"):
        parse_curriculum(data, "cur.yaml")
    data["network"] = {"inputs": ["track"]}
    assert parse_curriculum(data, "cur.yaml").network.inputs == ("track",)


def test_an_off_grid_fix_is_clipped_to_the_grid():
    """A GPS fix off the grid (a fault model's) still gives inputs, from the nearest cell."""
    layouts = LayoutBatch(np.zeros((1, 4, 4), bool), np.array([[0, 0]]), np.array([[3, 3]]),
                          ("a",))
    world = GridBatch(layouts)
    track = Track(1, (4, 4))
    track.start(np.arange(1), np.array([[-2, 7]]), world.goal)
    np.testing.assert_array_equal(track.features(np.array([[-2, 7]])),
                                  track.features(np.array([[0, 3]])))


def test_onnx_export_refuses_a_tracked_policy(lstm_policy, tiny_curriculum, tmp_path, run_cli):
    net = dataclasses.replace(tiny_curriculum.network, inputs=("track",))
    short = dataclasses.replace(tiny_curriculum, network=net,
                                lessons=(Lesson((8, 8), 2, 256, max_steps=60),))
    options = TrainOptions("ppo-lstm", short, memory=4, seed=2, init_from=str(lstm_policy))
    write_artifact(tmp_path / "trk", train(options), options, "tests", eval_episodes=0)
    result = run_cli("export", str(tmp_path / "trk"), "--onnx", str(tmp_path / "x.onnx"))
    assert result.code != 0
    assert "network.inputs" in result.err and "Traceback" not in result.err
    assert not (tmp_path / "x.onnx").exists()
