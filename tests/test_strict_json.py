"""Every ``--json`` output is strict JSON (RFC 8259): a parser without NaN or Infinity reads it.

The campaign's own files are parsed the same way in tests/campaign/test_fixture.py.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from assure.strict_json import dumps

UNSOLVABLE = {"size": [5, 5], "obstacles": [[3, 4], [4, 3]], "start": [0, 0], "goal": [4, 4]}
"""The goal walled into its corner: no path, so SPL (over solvable episodes) is undefined."""
OPEN = {"size": [5, 5], "obstacles": [[2, 2]], "start": [0, 0], "goal": [4, 1]}


def strict(text: str) -> Any:
    """``json.loads`` that refuses NaN, Infinity and -Infinity, as JSON.parse does."""
    def refuse(name: str) -> None:
        raise ValueError(f"not JSON: {name}")

    return json.loads(text, parse_constant=refuse)


def test_the_strict_parser_refuses_what_python_writes_by_default():
    with pytest.raises(ValueError, match="NaN"):
        strict(json.dumps({"spl": float("nan")}))
    assert strict(dumps({"spl": float("nan"), "x": [float("-inf"), 1.0]})) == {
        "spl": None, "x": [None, 1.0]}


@pytest.fixture
def suite(tmp_path: Path) -> Path:
    path = tmp_path / "suite.json"
    path.write_text(json.dumps({"layouts": [UNSOLVABLE, {**OPEN, "id": "open"}]}))
    return path


def test_evaluate_json_without_a_solvable_layout_says_spl_is_undefined(run_cli, tmp_path):
    path = tmp_path / "unsolvable.json"
    path.write_text(json.dumps({"layouts": [UNSOLVABLE]}))
    res = run_cli("evaluate", "--navigator", "heuristic", "--suite", str(path),
                  "--max-steps", "20", "--json", "--records", str(tmp_path / "r.jsonl"))
    assert res.code == 0, res.err
    found = strict(res.out)
    assert found["spl"] is None and "no solvable layout" in found["spl_undefined"]
    for line in (tmp_path / "r.jsonl").read_text().splitlines():
        strict(line)
    text = run_cli("evaluate", "--navigator", "heuristic", "--suite", str(path),
                   "--max-steps", "20")
    assert text.code == 0 and "SPL undefined (no solvable layout)" in text.out


def test_scenario_coverage_falsify_and_distinct_json_are_strict(run_cli, suite, tmp_path):
    for args in (
        ("scenarios", "coverage", str(suite), "--json"),
        ("falsify", "--navigator", "heuristic", "--size", "6", "--budget-episodes", "64",
         "--max-steps", "40", "--out", str(tmp_path / "cx.json"), "--json",
         "--summary", str(tmp_path / "summary.json")),
        ("distinct", "--train", str(suite), "--test", str(suite), "--json",
         "--out", str(tmp_path / "distinct.json")),
    ):
        res = run_cli(*args)
        assert res.code in (0, 1), res.err  # distinct exits 1: the suites are the same
        strict(res.out)
    for name in ("summary.json", "distinct.json"):
        strict((tmp_path / name).read_text())


def test_equivalence_json_is_strict(run_cli, mlp_policy: Path, tmp_path: Path):
    pytest.importorskip("onnxruntime")
    model = tmp_path / "ppo.onnx"
    assert run_cli("export", str(mlp_policy), "--onnx", str(model)).code == 0
    res = run_cli("equivalence", str(mlp_policy), str(model), "--config", "8:4",
                  "--episodes", "4", "--json", "--out", str(tmp_path / "eq.json"))
    assert res.code == 0, res.err
    assert strict(res.out)["equivalent"] is True
    strict((tmp_path / "eq.json").read_text())
