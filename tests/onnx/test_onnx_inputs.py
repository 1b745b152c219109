"""ONNX files, deployment artifacts and plugin module trees are inputs of the evidence:
swapping one after the campaign makes the evidence stale and a resume re-runs its units."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

pytest.importorskip("onnxruntime")

from assure.campaign.run import run_campaign  # noqa: E402
from assure.gate import run_gate  # noqa: E402

sys.path.insert(0, str(Path(__file__).parents[1] / "gate"))
from conftest import write_project  # noqa: E402

PLUGIN = '''from assure.navigators.heuristic import HeuristicNavigator

from myplug.helper import LABEL


class Nav(HeuristicNavigator):
    name = LABEL
'''


def test_a_swapped_onnx_file_is_stale_and_re_run(tmp_path: Path, mlp_policy: Path,
                                                 lstm_policy: Path) -> None:
    from assure.training.export_onnx import export_onnx

    root = tmp_path / "project"
    config = write_project(root, mlp_policy, navigators=[{"name": "heuristic"}],
                           candidates=[{"policy": "deploy/tiny.onnx", "shield": "mask+rta"}])
    export_onnx(mlp_policy, root / "deploy" / "tiny.onnx")
    run_campaign(config, out=root / "out")
    export_onnx(lstm_policy, root / "deploy" / "tiny.onnx")  # another model, same name
    result = run_gate(root / "out", root=root, policy=root / "policy.yaml")
    assert not result.passed
    assert any("deploy/tiny.onnx" in s and "changed" in s for s in result.stale), result.stale
    assert run_campaign(config, out=root / "out").n_units_run > 0


def test_a_changed_plugin_helper_module_is_stale_and_re_run(
        tmp_path: Path, mlp_policy: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    pkg = tmp_path / "plugins" / "myplug"
    pkg.mkdir(parents=True)
    (pkg / "__init__.py").write_text("")
    (pkg / "nav.py").write_text(PLUGIN)
    (pkg / "helper.py").write_text('LABEL = "my-plugin"\n')
    monkeypatch.syspath_prepend(str(tmp_path / "plugins"))
    root = tmp_path / "project"
    config = write_project(root, mlp_policy, navigators=[{"name": "myplug.nav:Nav"}])
    run_campaign(config, out=root / "out")
    assert run_gate(root / "out", root=root, policy=root / "policy.yaml").passed
    (pkg / "helper.py").write_text('LABEL = "my-plugin"  # changed\n')
    result = run_gate(root / "out", root=root, policy=root / "policy.yaml")
    assert any(s.startswith("input plugin:myplug.nav:Nav: its module tree changed")
               for s in result.stale), result.stale
    assert run_campaign(config, out=root / "out").n_units_run > 0
