"""Outputs that alias inputs: every command that writes refuses an output path resolving to
one of its inputs (the same path, a symlink, a hard link), before any work, and the input
is left intact; files written beside a named output are refused if present, without --force."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import pytest
import yaml

from assure.world.sampling import sample_layouts
from assure.world.suite import save_suite

SPEC = {"families": [{"family": "corridor", "count": 1, "sizes": [12]}], "seed": 1}


def _tree(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in sorted(root.rglob("*")) if p.is_file()}


@pytest.fixture
def project(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.chdir(tmp_path)
    save_suite(tmp_path / "suite.json", sample_layouts((8, 8), 4, 3, 5).layouts())
    (tmp_path / "spec.yaml").write_text(yaml.safe_dump(SPEC))
    return tmp_path


def _refused(run_cli, root: Path, *argv: str, needle: str = "is the input") -> str:
    before = _tree(root)
    res = run_cli(*argv)
    assert res.code == 2, (argv, res.err)
    assert res.err.count("\n") == 1 and res.err.startswith("assure: error: "), res.err
    assert needle in res.err, res.err
    assert _tree(root) == before, "a refused command changed a file"
    return res.err


@pytest.mark.parametrize("argv", [
    ("evaluate", "--navigator", "heuristic", "--suite", "suite.json", "--records", "suite.json"),
    ("evaluate", "--navigator", "heuristic", "--suite", "suite.json", "--records",
     "./sub/../suite.json"),
    ("scenarios", "generate", "--suite", "spec.yaml", "--out", "spec.yaml"),
    ("scenarios", "coverage", "suite.json", "--fill-gaps", "suite.json", "--suite", "spec.yaml"),
    ("scenarios", "coverage", "suite.json", "--fill-gaps", "spec.yaml", "--suite", "spec.yaml"),
    ("distinct", "--train", "suite.json", "--test", "suite.json", "--out", "suite.json"),
])
def test_an_output_that_is_an_input_is_refused(run_cli, project: Path, argv) -> None:
    _refused(run_cli, project, *argv)


def test_a_link_to_an_input_is_refused(run_cli, project: Path) -> None:
    os.symlink(project / "suite.json", project / "soft.json")
    os.link(project / "suite.json", project / "hard.json")
    for out in ("soft.json", "hard.json"):
        _refused(run_cli, project, "evaluate", "--navigator", "heuristic", "--suite",
                 "suite.json", "--records", out)


def test_an_output_inside_an_input_policy_folder_is_refused(run_cli, project, mlp_policy):
    _refused(run_cli, mlp_policy, "evaluate", "--navigator", str(mlp_policy), "--size", "8",
             "--obstacles", "4", "--episodes", "2", "--records",
             str(mlp_policy / "manifest.json"), needle="inside the input folder")


def test_the_gate_never_writes_over_the_evidence(run_cli, project: Path) -> None:
    ev = project / "ev"
    ev.mkdir()
    (ev / "evidence.json").write_text("{}")
    (ev / "results.json").write_text("{}")
    for name in ("evidence.json", "results.json"):
        _refused(run_cli, project, "gate", "--evidence", "ev", "--junit", f"ev/{name}")


def test_report_never_writes_over_its_inputs_nor_beside_them_unasked(run_cli, project) -> None:
    ev = project / "ev"
    ev.mkdir()
    (ev / "evidence.json").write_text("{}")
    (ev / "results.json").write_text("{}")
    _refused(run_cli, project, "report", "--evidence", "ev", "--out", "ev/results.json")
    (project / "summary.md").write_text("the user's own notes")
    _refused(run_cli, project, "report", "--evidence", "ev", "--out", "r.html",
             needle="would also write summary.md, which exists; add --force")


def test_run_campaign_out_dot_never_writes_over_a_suite_it_reads(run_cli, project) -> None:
    (project / "suites").mkdir()
    save_suite(project / "suites" / "mine.json", sample_layouts((8, 8), 4, 3, 5).layouts())
    cfg = {"name": "t", "seed": 1, "max_steps": 60, "navigators": [{"name": "heuristic"}],
           "paper": {"episodes": 4, "configurations": [[8, 4]]},
           "suites": [{"name": "mine", "file": "suites/mine.json"}]}
    (project / "c.yaml").write_text(yaml.safe_dump(cfg))
    err = _refused(run_cli, project, "run-campaign", "--config", "c.yaml", "--out", ".")
    assert "suites/mine.json" in err
    assert not (project / "campaign.sqlite").exists()


def test_help_names_every_file_written(run_cli) -> None:
    for argv, names in ((("report",), ("summary.md", "argument.gsn.yaml")),
                        (("run-campaign",), ("suites/NAME.json", "campaign.sqlite")),
                        (("export",), ("OUT.onnx.json",))):
        res = run_cli(*argv, "--help")
        text = " ".join(res.out.split())
        assert all(n in text for n in names), (argv, text)


def test_a_too_long_output_name_is_one_line(run_cli, project: Path) -> None:
    _refused(run_cli, project, "evaluate", "--navigator", "heuristic", "--suite", "suite.json",
             "--records", "x" * 300 + ".jsonl", needle="file name too long")
