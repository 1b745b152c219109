"""An ONNX graph that never returns (a ``Loop`` of 2^62 iterations, issue 29 item 9) is
stopped by the per-call time bound (assure/navigators/bound.py) at the load-time contract
check: one line, exit 2, nothing written, the file intact."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from assure.navigators import onnx_format as fmt
from assure.navigators.bound import BOUND_ENV

pytest.importorskip("onnxruntime")


def _endless(exported: bytes, trips: int) -> bytes:
    """The exported graph with its probabilities passed through a ``Loop`` of ``trips``
    iterations (each an Identity): standard operators only, every check passes."""
    import onnx
    from onnx import TensorProto, helper

    model = onnx.load_from_string(exported)
    graph = model.graph
    for node in graph.node:  # the node that made `probs` now makes `probs_raw`
        node.output[:] = ["probs_raw" if o == fmt.PROBS else o for o in node.output]
    body = helper.make_graph(
        [helper.make_node("Identity", ["cond_in"], ["cond_out"]),
         helper.make_node("Identity", ["v_in"], ["v_out"])], "spin",
        [helper.make_tensor_value_info("i", TensorProto.INT64, []),
         helper.make_tensor_value_info("cond_in", TensorProto.BOOL, []),
         helper.make_tensor_value_info("v_in", TensorProto.FLOAT, None)],
        [helper.make_tensor_value_info("cond_out", TensorProto.BOOL, []),
         helper.make_tensor_value_info("v_out", TensorProto.FLOAT, None)])
    graph.initializer.extend([helper.make_tensor("trips", TensorProto.INT64, [], [trips]),
                              helper.make_tensor("go", TensorProto.BOOL, [], [True])])
    graph.node.append(helper.make_node("Loop", ["trips", "go", "probs_raw"], [fmt.PROBS],
                                       body=body))
    return model.SerializeToString()


@pytest.fixture(scope="module")
def exported(mlp_policy: Path, tmp_path_factory: pytest.TempPathFactory) -> bytes:
    from assure.training.export_onnx import export_onnx

    out = tmp_path_factory.mktemp("onnx") / "model.onnx"
    export_onnx(mlp_policy, out)
    return out.read_bytes()


def test_a_short_loop_still_flies(run_cli, exported: bytes, tmp_path: Path) -> None:
    # The same graph with 3 iterations: the Loop is no refusal of its own.
    (tmp_path / "m.onnx").write_bytes(_endless(exported, 3))
    res = run_cli("evaluate", "--navigator", str(tmp_path / "m.onnx"), "--size", "8",
                  "--obstacles", "4", "--episodes", "4", "--json")
    assert res.code == 0, res.err


def test_an_endless_loop_is_stopped_at_the_load_time_check(run_cli, exported: bytes,
                                                           tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setenv(BOUND_ENV, "1")
    model = tmp_path / "m.onnx"
    data = _endless(exported, 1 << 62)
    model.write_bytes(data)
    records = tmp_path / "records.jsonl"
    t0 = time.monotonic()
    res = run_cli("evaluate", "--navigator", str(model), "--size", "8", "--obstacles", "4",
                  "--episodes", "4", "--records", str(records))
    elapsed = time.monotonic() - t0
    assert res.code == 2, (res.code, res.err)
    assert res.err.count("\n") == 1 and res.err.startswith("assure: error: "), res.err
    assert "still running after 1 s" in res.err and str(model) in res.err, res.err
    assert "Traceback" not in res.err and res.out == ""
    assert elapsed < 30, elapsed  # stopped by the bound, not by the loop ending
    assert not records.exists() and model.read_bytes() == data
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.onnx"]


def _cli(args: list[str], cwd: Path, **env: str):
    """``assure ARGS`` in a process of its own: what reaches file descriptor 2 (C libraries'
    logs included, which an in-process capture misses) is what a user sees."""
    import os
    import subprocess
    import sys

    full = {**os.environ, "PYTHONPATH": str(Path(__file__).parents[2]), **env}
    return subprocess.run([sys.executable, "-m", "assure", *args], cwd=cwd, env=full,
                          capture_output=True, text=True, timeout=300, check=False)


def test_onnxruntime_logs_add_no_line_to_the_error(exported: bytes, tmp_path: Path) -> None:
    # onnxruntime logs from C, to fd 2: a warning for the unused initializer as the session
    # is built, an error line as the bound stops the Loop (issue 29 item 30).
    import onnx
    from onnx import TensorProto, helper

    model = onnx.load_from_string(_endless(exported, 1 << 62))
    model.graph.initializer.append(helper.make_tensor("unused", TensorProto.FLOAT, [1], [0]))
    (tmp_path / "m.onnx").write_bytes(model.SerializeToString())
    res = _cli(["evaluate", "--navigator", "m.onnx", "--size", "8", "--obstacles", "4",
                "--episodes", "4"], tmp_path, **{BOUND_ENV: "1"})
    assert res.returncode == 2, res.stderr
    assert res.stderr.count("\n") == 1, res.stderr
    assert res.stderr.startswith("assure: error: navigator 'm.onnx'"), res.stderr
    assert "still running after 1 s" in res.stderr


