"""The manifest's selection block: written on the development stream, checked when read."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from assure.errors import InputError, IntegrityError
from assure.training.artifact import load_policy
from assure.training.selection import (
    RULE,
    check_selection,
    chosen,
    record_selection,
    selection_block,
)

ROOT = Path(__file__).resolve().parents[2]


def _block(**change: object) -> dict:
    block = selection_block(
        stream="development", campaign_seed=1000, episodes=2000, shield="off", rule=RULE,
        command="python benchmarks/seed_spread.py ...", configurations=["32/128", "32/256"],
        candidates=[{"policy": "a", "seed": 2, "successes": [1997, 1907], "collisions": [1, 19]},
                    {"policy": "b", "seed": 0, "successes": [1998, 1884], "collisions": [0, 21]}],
        chosen="a")
    return {**block, **change}


def test_a_block_names_one_chosen_candidate() -> None:
    block = _block()
    assert chosen(block)["policy"] == "a"
    assert [c["chosen"] for c in block["candidates"]] == [True, False]


@pytest.mark.parametrize("change,field", [
    ({"stream": "release"}, "selection.stream"),
    ({"episodes": -1}, "selection.episodes"),
    ({"extra": 1}, "selection.extra"),
    ({"configurations": []}, "selection.configurations"),
    ({"candidates": []}, "selection.candidates"),
])
def test_bad_blocks_are_refused_naming_the_field(change: dict, field: str) -> None:
    with pytest.raises(InputError, match=field):
        check_selection(_block(**change), "m.json")


def test_bad_candidates_are_refused_naming_the_field() -> None:
    block = _block()
    block["candidates"][1]["successes"] = [1998]
    with pytest.raises(InputError, match=r"candidates\[1\]\.successes"):
        check_selection(block, "m.json")
    block = _block()
    block["candidates"][1]["chosen"] = True
    with pytest.raises(InputError, match="exactly one candidate"):
        check_selection(block, "m.json")
    block = _block()
    block["candidates"][0]["collisions"] = [1, 2001]
    with pytest.raises(InputError, match=r"candidates\[0\]\.collisions"):
        check_selection(block, "m.json")


def test_recorded_block_keeps_the_folder_loadable_and_a_bad_one_refuses_it(
        tmp_path: Path) -> None:
    folder = tmp_path / "p"
    shutil.copytree(ROOT / "policies" / "ppo", folder)
    record_selection(folder, _block())
    _, manifest = load_policy(folder)
    assert manifest["selection"]["stream"] == "development"
    data = json.loads((folder / "manifest.json").read_text())
    data["selection"]["stream"] = "release"
    (folder / "manifest.json").write_text(json.dumps(data))
    with pytest.raises(IntegrityError, match="selection.stream"):
        load_policy(folder)
