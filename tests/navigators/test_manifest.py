"""A policy folder's manifest.json, known in one module (assure.navigators.manifest)."""

from __future__ import annotations

import hashlib
from pathlib import Path

import pytest

from assure.errors import InputError
from assure.navigators.manifest import (
    MANIFEST,
    is_policy_folder,
    manifest_sha256,
    read_manifest,
)


def test_a_folder_with_a_manifest_is_a_policy_folder(tmp_path: Path) -> None:
    assert not is_policy_folder(tmp_path)
    (tmp_path / MANIFEST).write_text('{"algorithm": "ppo"}')
    assert is_policy_folder(tmp_path) and read_manifest(tmp_path) == {"algorithm": "ppo"}
    assert manifest_sha256(tmp_path) == hashlib.sha256(b'{"algorithm": "ppo"}').hexdigest()


@pytest.mark.parametrize(("text", "needle"), [
    ("[1, 2]", "a JSON list, not a manifest object; restore the policy folder"),
    ("{", "not valid JSON"),
])
def test_a_manifest_that_is_not_an_object_is_refused_in_one_line(tmp_path: Path, text: str,
                                                                needle: str) -> None:
    (tmp_path / MANIFEST).write_text(text)
    with pytest.raises(InputError) as caught:
        read_manifest(tmp_path)
    message = str(caught.value)
    assert needle in message and str(tmp_path / MANIFEST) in message and "\n" not in message
