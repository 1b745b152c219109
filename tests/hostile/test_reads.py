"""Hostile input files: every reader refuses in one line, saying what is actually wrong."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from assure.errors import InputError
from assure.inputs import json_depth, parse_yaml, read_text
from assure.limits import MAX_INPUT_BYTES, MAX_JSON_DEPTH, MAX_YAML_ALIASES

LAYOUT = {"size": [8, 8], "obstacles": [], "start": [0, 0], "goal": [7, 7]}


def _one_line(res) -> str:
    assert res.code == 2, res.err
    assert res.err.count("\n") == 1 and res.err.startswith("assure: error: "), res.err
    return res.err


def test_a_fifo_is_refused_without_blocking(run_cli, tmp_path: Path) -> None:
    fifo = tmp_path / "pipe.json"
    os.mkfifo(fifo)  # before the fix, reading it blocked for ever
    assert "is a FIFO" in _one_line(run_cli("layout", "check", str(fifo)))


@pytest.mark.parametrize("device", ["/dev/zero", "/dev/null"])
def test_a_device_is_refused_not_read(run_cli, device: str) -> None:
    # /dev/zero filled memory; /dev/null read as an empty file or "no such file".
    assert "character device" in _one_line(run_cli("layout", "check", device))
    assert "character device" in _one_line(run_cli("requirements", "check", device))


def test_a_folder_is_named_as_a_folder(run_cli, tmp_path: Path) -> None:
    err = _one_line(run_cli("ffa", "check", str(tmp_path)))
    assert "is a folder" in err and "no such file" not in err


def test_non_utf8_says_so(run_cli, tmp_path: Path) -> None:
    path = tmp_path / "latin.json"
    path.write_bytes(b'{"id": "caf\xe9"}')
    err = _one_line(run_cli("layout", "check", str(path)))
    assert "not UTF-8" in err and "0xe9" in err and "check the path" not in err


def test_an_oversized_file_is_refused_before_reading(tmp_path: Path) -> None:
    path = tmp_path / "big.json"
    with open(path, "wb") as handle:
        handle.truncate(MAX_INPUT_BYTES + 1)  # sparse: no disk used
    with pytest.raises(InputError, match="input limit"):
        read_text(path)


def test_deep_json_is_refused_not_a_recursion_error(run_cli, tmp_path: Path) -> None:
    path = tmp_path / "deep.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    assert "nested 100000 deep" in _one_line(run_cli("layout", "check", str(path)))
    assert "nested" in _one_line(run_cli("scenarios", "coverage", str(path)))


def test_json_depth_ignores_brackets_in_strings() -> None:
    assert json_depth(json.dumps({"layouts": [LAYOUT], "id": "[[[[{{{{"})) == 4
    assert json_depth("[" * (MAX_JSON_DEPTH + 1) + "]" * (MAX_JSON_DEPTH + 1)) == 65


def _depth(value) -> int:
    if isinstance(value, list):
        return 1 + max(map(_depth, value), default=0)
    if isinstance(value, dict):
        return 1 + max(map(_depth, value.values()), default=0)
    return 0


_TEXT = st.text(alphabet='[]{}"\\ax\n', max_size=6)
_JSON = st.recursive(st.none() | st.integers() | _TEXT,
                     lambda inner: st.lists(inner, max_size=3)
                     | st.dictionaries(_TEXT, inner, max_size=3), max_leaves=20)


@given(_JSON)
def test_json_depth_is_the_parsed_depth_with_or_without_escapes(value) -> None:
    # Two paths: text with a backslash (escaped quotes possible) and text without one.
    assert json_depth(json.dumps(value)) == _depth(value)



def test_duplicate_yaml_keys_are_refused(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="duplicate key 'seed'"):
        parse_yaml("seed: 1\nname: x\nseed: 2\n", "c.yaml")


def test_a_yaml_alias_flood_is_refused() -> None:
    text = "a: &a [1]\n" + "".join(f"k{i}: *a\n" for i in range(MAX_YAML_ALIASES + 1))
    with pytest.raises(InputError, match="aliases"):
        parse_yaml(text, "bomb.yaml")


def test_duplicate_keys_in_a_campaign_and_a_suite_file(run_cli, tmp_path: Path) -> None:
    campaign = tmp_path / "c.yaml"
    campaign.write_text("navigators: [{name: heuristic}]\nseed: 1\nseed: 2\n")
    assert "duplicate key 'seed'" in _one_line(run_cli("run-campaign", "--config",
                                                       str(campaign)))
    spec = tmp_path / "s.yaml"
    spec.write_text("families: [{family: corridor, count: 1}]\ncount: 1\nfamilies: []\n")
    err = _one_line(run_cli("scenarios", "generate", "--suite", str(spec), "--out",
                            str(tmp_path / "o.json")))
    assert "duplicate key 'families'" in err and not (tmp_path / "o.json").exists()


def test_a_huge_grid_is_refused_not_allocated(run_cli, tmp_path: Path) -> None:
    path = tmp_path / "huge.json"
    path.write_text(json.dumps({**LAYOUT, "size": [10_000, 10_000]}))
    assert "at most 256" in _one_line(run_cli("evaluate", "--navigator", "heuristic",
                                              "--suite", str(path)))
    assert "at most 256" in _one_line(run_cli("layout", "check", str(path)))


def test_an_empty_suite_is_refused_by_evaluate(run_cli, tmp_path: Path) -> None:
    path = tmp_path / "empty.json"
    path.write_text('{"layouts": []}')
    assert "holds no layouts" in _one_line(run_cli("evaluate", "--navigator", "heuristic",
                                                   "--suite", str(path)))


@pytest.mark.parametrize("size", [[1, 256], [256, 1], [1, 2]])
def test_a_grid_side_of_1_is_refused_naming_file_and_field(run_cli, tmp_path: Path,
                                                          size: list[int]) -> None:
    layout = {"size": size, "obstacles": [], "start": [0, 0],
              "goal": [0, 1] if size[0] == 1 else [1, 0]}
    path = tmp_path / "thin.json"
    path.write_text(json.dumps(layout))
    suite = tmp_path / "suite.json"
    suite.write_text(json.dumps({"layouts": [LAYOUT, layout]}))
    before = {p.name: p.read_bytes() for p in tmp_path.iterdir()}
    needle = f"field 'size' {size} must be at least 2"
    assert f"{path}: {needle}" in _one_line(run_cli("layout", "check", str(path)))
    assert f"{suite}: layout 1: {needle}" in _one_line(run_cli("layout", "check", str(suite)))
    records = tmp_path / "records.jsonl"
    assert needle in _one_line(run_cli("evaluate", "--navigator", "heuristic", "--suite",
                                       str(suite), "--records", str(records)))
    assert {p.name: p.read_bytes() for p in tmp_path.iterdir()} == before  # nothing written
