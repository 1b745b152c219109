"""A campaign worker loads and contract-checks a learned navigator once per content, and
still refuses a policy folder whose files changed since."""

import shutil
from pathlib import Path

import pytest

pytest.importorskip("torch")

from assure.errors import IntegrityError  # noqa: E402
from assure.evaluation import build  # noqa: E402
from assure.evaluation.build import build_navigator, loaded_navigator  # noqa: E402


def test_a_policy_is_loaded_once_per_content(mlp_policy: Path, tmp_path: Path,
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    folder = tmp_path / "ppo"
    shutil.copytree(mlp_policy, folder)
    loads = []
    real = build.make_navigator
    monkeypatch.setattr(build, "make_navigator", lambda name: loads.append(name) or real(name))
    first = loaded_navigator(str(folder))
    assert loaded_navigator(str(folder)) is first and len(loads) == 1
    shielded = build_navigator(str(folder), "mask", reuse=True)
    assert shielded.inner is first and len(loads) == 1  # a fresh shield around it
    assert loaded_navigator("heuristic") is not loaded_navigator("heuristic")  # baselines


def test_a_file_changed_after_the_first_load_is_refused(mlp_policy: Path,
                                                        tmp_path: Path) -> None:
    folder = tmp_path / "ppo"
    shutil.copytree(mlp_policy, folder)
    loaded_navigator(str(folder))
    weights = folder / "policy.safetensors"
    data = bytearray(weights.read_bytes())
    data[-3] ^= 0xFF
    weights.write_bytes(bytes(data))
    with pytest.raises(IntegrityError, match="sha256 does not match"):
        loaded_navigator(str(folder))
    (folder / "extra.bin").write_bytes(b"")
    with pytest.raises(IntegrityError):
        build_navigator(str(folder), reuse=True)
