"""Policy artifacts: a tiny run loads and navigates; tampered or foreign files are refused."""

from __future__ import annotations

import json
import pickle
import shutil
from pathlib import Path

import numpy as np
import pytest
import torch as th

from assure.errors import IntegrityError
from assure.evaluation.runner import evaluate_config
from assure.navigators.registry import make_navigator
from assure.training.artifact import MANIFEST, WEIGHTS, load_navigator, load_policy
from assure.world.gridbatch import GridBatch
from assure.world.sampling import sample_layouts


def _copy(src: Path, tmp_path: Path) -> Path:
    dst = tmp_path / src.name
    shutil.copytree(src, dst)
    return dst


def test_tiny_run_writes_a_complete_folder(lstm_policy: Path) -> None:
    manifest = json.loads((lstm_policy / MANIFEST).read_text())
    assert manifest["algorithm"] == "ppo-lstm" and manifest["memory"] == 4
    assert set(manifest["files"]) == {WEIGHTS, "training_log.json", "training_log.csv",
                                      "training_set.json"}
    assert [ls["size"] for ls in manifest["curriculum"]] == [[8, 8], [12, 12]]
    assert all(ls["steps"] >= ls["budget"] for ls in manifest["curriculum"])
    tset = json.loads((lstm_policy / "training_set.json").read_text())
    assert tset["sampler"] == "assure.world.sampling.LayoutStream"
    assert [ls["n_obstacles"] for ls in tset["lessons"]] == [2, 6]
    assert all(ls["n_layouts"] >= 8 for ls in tset["lessons"])


@pytest.mark.parametrize("which", ["lstm_policy", "mlp_policy"])
def test_policy_loads_and_navigates(which: str, request: pytest.FixtureRequest) -> None:
    folder = request.getfixturevalue(which)
    nav = make_navigator(str(folder))
    result = evaluate_config(nav, 8, 2, 16, seed=1, max_steps=60)
    assert len(result) == 16
    assert set(result.columns["outcome"]) <= {"success", "collision", "timeout"}
    view = GridBatch(sample_layouts((8, 8), 2, 5, seed=2)).view()
    probs, _ = nav.distribution(view, nav.initial_state(5, view))
    np.testing.assert_allclose(probs.sum(axis=1), 1.0, rtol=1e-6)


def test_navigator_gives_the_policys_own_distribution(lstm_policy: Path) -> None:
    policy, _ = load_policy(lstm_policy)
    nav = load_navigator(lstm_policy)
    world = GridBatch(sample_layouts((8, 8), 2, 4, seed=4), max_steps=60)
    state = nav.initial_state(4, world.view())
    lstm = policy.lstm_actor
    zeros = th.zeros(lstm.num_layers, 4, lstm.hidden_size)
    sb3_state, starts = (zeros, zeros), th.ones(4)
    rng = np.random.default_rng(0)
    for t in range(12):
        view = world.view()
        probs, state = nav.distribution(view, state)
        with th.no_grad():
            obs = th.as_tensor(view.obs)
            dist, sb3_state = policy.get_distribution(obs, sb3_state, starts)
        # Running episodes: the policy's own; finished ones are never flown (all zero).
        live = view.active
        np.testing.assert_allclose(probs[live], dist.distribution.probs.numpy()[live], atol=1e-6)
        assert (probs[~live] == 0).all()
        starts = th.zeros(4)
        if t == 5:  # restart episode 2: the navigator's reset must match SB3's reset
            state = nav.reset_state(state, np.array([2]), view)
            starts[2] = 1.0
        world.step(rng.integers(4, size=4))


def test_reset_state_zeroes_only_restarted_episodes(lstm_policy: Path) -> None:
    nav = load_navigator(lstm_policy)
    view = GridBatch(sample_layouts((8, 8), 2, 3, seed=4)).view()
    _, state = nav.distribution(view, nav.initial_state(3, view))
    h, c = nav.reset_state(state, np.array([1]), view)
    assert float(h[:, 1].abs().sum()) == 0.0 and float(c[:, 1].abs().sum()) == 0.0
    assert float(h[:, 0].abs().sum()) > 0.0 and float(state[0][:, 1].abs().sum()) > 0.0


def test_tampered_weights_are_refused(lstm_policy: Path, tmp_path: Path) -> None:
    folder = _copy(lstm_policy, tmp_path)
    data = bytearray((folder / WEIGHTS).read_bytes())
    data[-3] ^= 0xFF
    (folder / WEIGHTS).write_bytes(bytes(data))
    with pytest.raises(IntegrityError, match="sha256 does not match"):
        load_navigator(folder)


def test_truncated_weights_are_refused(lstm_policy: Path, tmp_path: Path) -> None:
    folder = _copy(lstm_policy, tmp_path)
    data = (folder / WEIGHTS).read_bytes()
    (folder / WEIGHTS).write_bytes(data[: len(data) // 2])
    with pytest.raises(IntegrityError, match="tampered or truncated"):
        load_navigator(folder)


def test_manifest_with_a_wrong_hash_is_refused(lstm_policy: Path, tmp_path: Path) -> None:
    folder = _copy(lstm_policy, tmp_path)
    manifest = json.loads((folder / MANIFEST).read_text())
    manifest["files"]["training_log.csv"] = "0" * 64
    (folder / MANIFEST).write_text(json.dumps(manifest))
    with pytest.raises(IntegrityError, match="training_log.csv: sha256"):
        load_navigator(folder)


def test_unlisted_file_and_unknown_format_are_refused(lstm_policy: Path, tmp_path: Path) -> None:
    folder = _copy(lstm_policy, tmp_path)
    (folder / "extra.bin").write_bytes(b"x")
    with pytest.raises(IntegrityError, match="not listed"):
        load_navigator(folder)
    (folder / "extra.bin").unlink()
    (folder / "release.json").write_text("{}")  # the release gate's sidecar is allowed
    load_navigator(folder)
    manifest = json.loads((folder / MANIFEST).read_text())
    (folder / MANIFEST).write_text(json.dumps({**manifest, "format": "sb3-zip"}))
    with pytest.raises(IntegrityError, match="format"):
        load_navigator(folder)
    (folder / MANIFEST).write_text("{not json")
    with pytest.raises(IntegrityError, match="not valid JSON"):
        load_navigator(folder)


class _Payload:
    """Unpickling this would create the marker file: proof the loader ran it."""

    marker: Path

    def __reduce__(self):
        return (Path.touch, (self.marker,))


@pytest.mark.parametrize("fix_hash", [False, True])
def test_pickle_named_as_a_policy_is_never_executed(
    lstm_policy: Path, tmp_path: Path, fix_hash: bool
) -> None:
    folder = _copy(lstm_policy, tmp_path)
    payload = _Payload()
    payload.marker = tmp_path / "pwned"
    (folder / WEIGHTS).write_bytes(pickle.dumps(payload))
    if fix_hash:  # the attacker also rewrote the manifest: the format check must still hold
        from assure.fileio import sha256_file

        manifest = json.loads((folder / MANIFEST).read_text())
        manifest["files"][WEIGHTS] = sha256_file(folder / WEIGHTS)
        (folder / MANIFEST).write_text(json.dumps(manifest))
    with pytest.raises(IntegrityError):
        load_navigator(folder)
    assert not payload.marker.exists()


def test_weights_that_do_not_fit_the_network_are_refused(
    lstm_policy: Path, mlp_policy: Path, tmp_path: Path
) -> None:
    from assure.fileio import sha256_file

    folder = _copy(lstm_policy, tmp_path)
    shutil.copy(mlp_policy / WEIGHTS, folder / WEIGHTS)
    manifest = json.loads((folder / MANIFEST).read_text())
    manifest["files"][WEIGHTS] = sha256_file(folder / WEIGHTS)
    (folder / MANIFEST).write_text(json.dumps(manifest))
    with pytest.raises(IntegrityError, match="does not fit"):
        load_navigator(folder)
