"""``assure train --init-from FOLDER``: a run that starts from a finished policy's weights."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest
import torch as th

from assure.distinct.spec import read_training_spec
from assure.errors import InputError, IntegrityError
from assure.training.artifact import load_policy
from assure.training.config import Lesson, Network
from assure.training.loop import TrainOptions, build_model, network_dict, train
from assure.training.policy_folder import write_artifact
from assure.training.warm_start import load_start
from assure.world.vecenv import GridVecEnv


def _child(curriculum, parent: Path, **kw) -> TrainOptions:
    short = dataclasses.replace(curriculum, lessons=(Lesson((8, 8), 2, 512, max_steps=60),))
    return TrainOptions("ppo-lstm", short, memory=4, seed=11, init_from=str(parent), **kw)


def _env(options: TrainOptions) -> GridVecEnv:
    lesson = options.curriculum.lessons[0]
    return GridVecEnv(options.curriculum.hyperparameters.n_envs, lesson.size,
                      lesson.n_obstacles, 5, lesson.max_steps)


def test_the_model_starts_from_the_folder_weights(lstm_policy, tiny_curriculum):
    options = _child(tiny_curriculum, lstm_policy)
    model = build_model(options, _env(options))
    parent, _ = load_policy(lstm_policy)
    fresh = {k: v.clone() for k, v in model.policy.state_dict().items()}
    load_start(model, lstm_policy, options.algo, network_dict(options))
    loaded = model.policy.state_dict()
    for key, value in parent.state_dict().items():
        assert th.equal(loaded[key], value), key
    assert any(not th.equal(fresh[k], loaded[k]) for k in fresh)  # not the random init


def test_the_manifest_and_training_set_keep_the_start(lstm_policy, tiny_curriculum, tmp_path):
    options = _child(tiny_curriculum, lstm_policy)
    manifest = write_artifact(tmp_path / "child", train(options), options, "tests",
                              eval_episodes=0)
    start = manifest["init_from"]
    parent_manifest = json.loads((lstm_policy / "manifest.json").read_text())
    assert start["folder"] == lstm_policy.as_posix()
    assert start["total_steps"] == parent_manifest["total_steps"]
    assert start["command"] == parent_manifest["command"]
    parent_set = json.loads((lstm_policy / "training_set.json").read_text())["lessons"]
    child_set = json.loads((tmp_path / "child" / "training_set.json").read_text())["lessons"]
    assert child_set[: len(parent_set)] == parent_set  # the parent's layouts first
    assert len(child_set) == len(parent_set) + 1
    spec = read_training_spec(tmp_path / "child")
    assert spec.n_layouts == sum(d["n_layouts"] for d in child_set)
    load_policy(tmp_path / "child")  # a policy folder like any other


def test_a_checkpoint_keeps_the_start_for_resume(lstm_policy, tiny_curriculum):
    options = _child(tiny_curriculum, lstm_policy)
    meta = json.loads(json.dumps(options.to_meta()))  # as the checkpoint stores it
    assert TrainOptions.from_meta(meta) == options


def test_another_network_is_refused(lstm_policy, tiny_curriculum):
    wide = dataclasses.replace(tiny_curriculum, network=Network(net_arch=(16, 16),
                                                                lstm_hidden_size=16))
    options = _child(wide, lstm_policy)
    with pytest.raises(InputError, match="network .* differs from the curriculum's"):
        train(options)


def test_another_algorithm_is_refused(mlp_policy, tiny_curriculum):
    with pytest.raises(InputError, match="its algorithm is ppo, not ppo-lstm"):
        train(_child(tiny_curriculum, mlp_policy))


def test_a_tampered_start_is_refused(lstm_policy, tiny_curriculum, tmp_path):
    bad = tmp_path / "bad"
    bad.mkdir()
    for path in lstm_policy.iterdir():
        (bad / path.name).write_bytes(path.read_bytes())
    weights = bytearray((bad / "policy.safetensors").read_bytes())
    weights[-1] ^= 0xFF
    (bad / "policy.safetensors").write_bytes(bytes(weights))
    with pytest.raises(IntegrityError, match="sha256 does not match"):
        train(_child(tiny_curriculum, bad))


def test_cli_refuses_a_bad_start_before_training(run_cli, tmp_path):
    out = tmp_path / "out"
    res = run_cli("train", "--algo", "ppo-lstm", "--memory", "4", "--init-from",
                  str(tmp_path / "missing"), "--out", str(out), "--no-progress")
    assert res.code == 2
    assert res.err.startswith("assure: error:") and "manifest.json" in res.err
    assert not out.exists()


def test_cli_refuses_init_from_with_resume(run_cli, tmp_path):
    res = run_cli("train", "--resume", str(tmp_path), "--init-from", str(tmp_path))
    assert res.code == 2 and "--init-from" in res.err
