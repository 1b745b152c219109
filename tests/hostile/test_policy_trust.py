"""Policy folders that prove integrity but not origin, or hold what no Grid-World policy
could: signed or refused, and never run."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
import torch as th
from safetensors.torch import load_file, save_file

from assure.errors import InputError, IntegrityError
from assure.fileio import sha256_file
from assure.training import trust
from assure.training.artifact import MANIFEST, WEIGHTS, load_navigator

SHIPPED = Path(__file__).parents[2] / "policies" / "ppo"
KEY = "k" * 40


@pytest.fixture
def policy(tmp_path: Path) -> Path:
    if not (SHIPPED / MANIFEST).is_file():
        pytest.skip("no shipped policies/ppo")
    folder = tmp_path / "ppo"
    shutil.copytree(SHIPPED, folder)
    return folder


@pytest.fixture(autouse=True)
def _no_key(monkeypatch) -> None:
    monkeypatch.delenv(trust.KEY_ENV, raising=False)
    monkeypatch.delenv(trust.KEY_FILE_ENV, raising=False)


def _edit_manifest(folder: Path, **fields) -> None:
    manifest = json.loads((folder / MANIFEST).read_text())
    manifest.update(fields)
    manifest["files"][WEIGHTS] = sha256_file(folder / WEIGHTS)  # the attacker re-hashes
    (folder / MANIFEST).write_text(json.dumps(manifest))


def _poison_weights(folder: Path, value: float) -> None:
    tensors = load_file(str(folder / WEIGHTS))
    name = sorted(k for k, v in tensors.items() if v.is_floating_point())[0]
    tensors[name] = tensors[name].clone()
    tensors[name].view(-1)[0] = value
    save_file(tensors, str(folder / WEIGHTS))
    _edit_manifest(folder)


@pytest.mark.parametrize("value", [float("nan"), float("inf")])
def test_non_finite_weights_are_refused(policy: Path, value: float) -> None:
    _poison_weights(policy, value)
    with pytest.raises(IntegrityError, match="NaN or infinite"):
        load_navigator(policy)


@pytest.mark.parametrize(("fields", "needle"), [
    ({"observation": {"shape": [8]}}, "observation shape"),
    ({"actions": ["N", "S"]}, "actions"),
    ({"network": {"net_arch": [10**9], "activation": "tanh"}}, "net_arch"),
    ({"network": {"net_arch": [64] * 100, "activation": "tanh"}}, "net_arch"),
    ({"network": {"net_arch": [-1], "activation": "tanh"}}, "net_arch"),
    ({"network": {"net_arch": [64, 64], "activation": "gelu"}}, "activation"),
])
def test_manifests_no_grid_world_policy_could_have_are_refused(
        policy: Path, fields: dict, needle: str) -> None:
    _edit_manifest(policy, **fields)
    with pytest.raises(IntegrityError, match=needle):
        load_navigator(policy)


def test_a_signed_policy_loads_and_an_edited_one_is_refused(policy: Path, monkeypatch) -> None:
    trust.sign_policy(policy, KEY.encode())
    monkeypatch.setenv(trust.KEY_ENV, KEY)
    load_navigator(policy)
    # Weights edited and the manifest re-hashed: the hashes agree, the signature does not.
    tensors = load_file(str(policy / WEIGHTS))
    name = sorted(tensors)[0]
    tensors[name] = tensors[name] + 0.01
    save_file(tensors, str(policy / WEIGHTS))
    _edit_manifest(policy)
    with pytest.raises(IntegrityError, match="signature does not match"):
        load_navigator(policy)


def test_with_a_key_set_an_unsigned_policy_is_refused(policy: Path, monkeypatch) -> None:
    load_navigator(policy)  # no key: integrity alone, as before
    monkeypatch.setenv(trust.KEY_ENV, KEY)
    with pytest.raises(IntegrityError, match="must be signed"):
        load_navigator(policy)


def test_a_policy_signed_with_another_key_is_refused(policy: Path, monkeypatch) -> None:
    trust.sign_policy(policy, b"o" * 40)
    monkeypatch.setenv(trust.KEY_ENV, KEY)
    with pytest.raises(IntegrityError, match="another key"):
        load_navigator(policy)


def test_a_short_key_is_refused(monkeypatch) -> None:
    monkeypatch.setenv(trust.KEY_ENV, "short")
    with pytest.raises(InputError, match="at least 32"):
        trust.signing_key()


def test_sign_policy_cli(run_cli, policy: Path, tmp_path: Path, monkeypatch) -> None:
    key_file = tmp_path / "release.key"
    key_file.write_text(KEY + "\n")
    res = run_cli("sign-policy", str(policy), "--key-file", str(key_file))
    assert res.code == 0, res.err
    trust.verify_signature(policy, KEY.encode())
    monkeypatch.setenv(trust.KEY_FILE_ENV, str(key_file))
    load_navigator(policy)


def test_check_finite_passes_finite_tensors() -> None:
    trust.check_finite({"w": th.ones(3), "i": th.tensor([1, 2])}, Path("p"))


def _retype_weight(folder: Path, dtype: th.dtype, value: float | None = None) -> str:
    """The first float weight stored as ``dtype`` (holding ``value`` at [0] if given), the
    manifest re-hashed as an attacker would; returns the tensor's name."""
    tensors = load_file(str(folder / WEIGHTS))
    name = sorted(k for k, v in tensors.items() if v.is_floating_point())[0]
    tensor = tensors[name].to(dtype).clone()
    if value is not None:
        tensor.view(-1)[0] = value
    tensors[name] = tensor
    save_file(tensors, str(folder / WEIGHTS))
    _edit_manifest(folder)
    return name


def test_float64_weights_beyond_float32_are_refused_after_the_cast(policy: Path) -> None:
    # 1e39 is finite as float64 (the stored dtype) and inf as float32 (the running one).
    name = _retype_weight(policy, th.float64, 1e39)
    with pytest.raises(IntegrityError, match=rf"{name}.*NaN or infinite values \(as "
                                             r"torch.float32\)"):
        load_navigator(policy)


def test_float64_weights_within_float32_still_load(policy: Path) -> None:
    _retype_weight(policy, th.float64, 0.5)
    load_navigator(policy)


@pytest.mark.parametrize("dtype", [th.int8, th.bool, th.float16])
def test_weights_of_a_dtype_that_would_be_cast_silently_are_refused(
        policy: Path, dtype: th.dtype) -> None:
    name = _retype_weight(policy, dtype)
    with pytest.raises(IntegrityError, match=rf"{name}.*stored as {dtype}, not float32"):
        load_navigator(policy)


@pytest.mark.parametrize(("dtype", "value", "needle"), [
    (th.float64, 1e39, "NaN or infinite"), (th.float16, None, "stored as torch.float16")])
def test_weight_refusals_through_the_cli_are_one_line(
        run_cli, policy: Path, tmp_path: Path, dtype, value, needle) -> None:
    _retype_weight(policy, dtype, value)
    before = {p.name: p.read_bytes() for p in policy.iterdir()}
    records = tmp_path / "records.jsonl"
    res = run_cli("evaluate", "--navigator", str(policy), "--size", "8", "--obstacles", "4",
                  "--episodes", "4", "--records", str(records))
    assert res.code == 2 and res.err.count("\n") == 1 and needle in res.err, res.err
    assert str(policy) in res.err and "Traceback" not in res.err
    assert not records.exists()
    assert {p.name: p.read_bytes() for p in policy.iterdir()} == before  # input intact
