"""Checking a policy folder's manifest and files imports no torch (seconds of a re-run)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from assure.errors import IntegrityError
from assure.training.manifest import read_manifest, verify_files

ROOT = Path(__file__).resolve().parents[2]
POLICY = ROOT / "policies" / "ppo"

CHECK = """
import sys
from pathlib import Path
from assure.campaign.preflight import _check_navigator
from assure.training.manifest import verify_folder
verify_folder(Path(sys.argv[1]))
_check_navigator("policies/ppo", Path(sys.argv[2]))
print('torch' in sys.modules)
"""


def test_preflight_checks_a_policy_folder_without_importing_torch() -> None:
    out = subprocess.run([sys.executable, "-c", CHECK, str(POLICY), str(ROOT)],
                         capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def test_the_torch_free_check_still_refuses_a_tampered_weight_file(tmp_path) -> None:
    folder = tmp_path / "ppo"
    shutil.copytree(POLICY, folder)
    weights = folder / "policy.safetensors"
    data = weights.read_bytes()
    weights.write_bytes(data[:-1] + bytes([data[-1] ^ 1]))
    with pytest.raises(IntegrityError, match="sha256 does not match"):
        verify_files(folder, read_manifest(folder))
