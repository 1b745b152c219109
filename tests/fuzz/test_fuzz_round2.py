"""Fuzz, round 2: outputs that alias inputs, foreign navigators that misbehave, hostile model
files. Each generated case must be refused as docs/limits.md promises (exit 2, one stderr
line, no traceback, no new file, every input byte for byte as it was), or, for a navigator
that writes into its view, must fly as if it had not (the shield sees what was sensed)."""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import zipfile
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st
from test_fuzz_cli import FAST, TIME_BOUND_S, _workdir, assert_refused

HOSTILE = Path(__file__).parents[1] / "hostile" / "foreign_navigators.py"


def _contents(root: Path) -> dict[str, str]:
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest()
            for p in root.rglob("*") if p.is_file() and not p.is_symlink()}


# ---- outputs that alias inputs ----------------------------------------------------------

ALIAS_COMMANDS = {
    "records": (["evaluate", "--navigator", "heuristic", "--suite", "tiny.json", "--records"],
                "tiny.json"),
    "generate": (["scenarios", "generate", "--suite", "spec.yaml", "--out"], "spec.yaml"),
    "fill-gaps": (["scenarios", "coverage", "tiny.json", "--suite", "spec.yaml",
                   "--fill-gaps"], "tiny.json"),
    "distinct": (["distinct", "--train", "tiny.json", "--test", "tiny.json", "--out"],
                 "tiny.json"),
    "junit": (["gate", "--evidence", "ev", "--junit"], "ev/evidence.json"),
    "report": (["report", "--evidence", "ev", "--out"], "ev/results.json"),
}


@st.composite
def aliased_output(draw: st.DrawFn) -> tuple[list[str], str, str]:
    """(argv without the output, the input it aliases, how the alias is written)."""
    argv, target = ALIAS_COMMANDS[draw(st.sampled_from(sorted(ALIAS_COMMANDS)))]
    form = draw(st.sampled_from(["same", "dot", "updown", "absolute", "symlink", "hardlink",
                                 "double-slash"]))
    return list(argv), target, form


def _alias(cwd: Path, target: str, form: str) -> str:
    if form == "symlink":
        os.symlink(cwd / target, cwd / "alias")
        return "alias"
    if form == "hardlink":
        os.link(cwd / target, cwd / "alias")
        return "alias"
    head, _, name = target.rpartition("/")
    folder = f"{head}/" if head else ""
    return {"same": target, "dot": f"./{target}", "updown": f"{folder}sub/../{name}",
            "absolute": str(cwd / target), "double-slash": f"{folder or './'}/{name}"}[form]


@FAST
@given(case=aliased_output())
def test_outputs_that_alias_inputs_are_refused(cli, case) -> None:
    argv, target, form = case
    cwd = _workdir()
    (cwd / "ev").mkdir()
    for name in ("evidence.json", "results.json"):
        (cwd / "ev" / name).write_text("{}")
    out = _alias(cwd, target, form)
    before = _contents(cwd)
    try:
        run = cli.run([*argv, out], cwd, timeout=TIME_BOUND_S)
        assert run.code == 2 and run.err.count("\n") == 1, (argv, out, run.err)
        assert "Traceback" not in run.err and "input" in run.err, run.err
        assert _contents(cwd) == before, f"{argv} {out}: an input changed"
    finally:
        shutil.rmtree(cwd, ignore_errors=True)


# ---- foreign navigators that misbehave --------------------------------------------------

BAD_SCRIPTS = st.one_of(
    st.fixed_dictionaries({"kind": st.just("row"), "row": st.integers(0, 50),
                           "value": st.sampled_from([float("nan"), float("inf"),
                                                     float("-inf"), -0.25, 2.0])}),
    st.fixed_dictionaries({"kind": st.just("scale"), "row": st.integers(0, 50),
                           "value": st.sampled_from([0.5, 1.5, -1.0, 1e6])}),
    st.fixed_dictionaries({"kind": st.just("columns"), "value": st.sampled_from([1, 2, 3, 5])}),
    st.fixed_dictionaries({"kind": st.just("rows"), "row": st.integers(0, 5)}),
    st.fixed_dictionaries({"kind": st.just("type")}),
    st.fixed_dictionaries({"kind": st.just("sleep"), "value": st.just(600)}),
    st.fixed_dictionaries({"kind": st.just("exit"), "value": st.sampled_from([0, 1, None])}),
    st.fixed_dictionaries({"kind": st.just("interrupt")}),
)
NAV_ARGS = ["evaluate", "--navigator", "foreign_navigators:Scripted", "--size", "10",
            "--obstacles", "20", "--episodes", "12", "--json", "--records", "out.jsonl"]


def _navigator_env(script: dict) -> dict[str, str]:
    return {"ASSURE_FUZZ_NAVIGATOR": json.dumps(script), "ASSURE_NAVIGATOR_CALL_S": "2"}


@FAST
@given(script=BAD_SCRIPTS, shield=st.sampled_from(["off", "mask", "mask+rta"]))
def test_misbehaving_navigators_fail_the_run(cli, script, shield) -> None:
    cwd = _workdir()
    shutil.copy(HOSTILE, cwd)
    before = _contents(cwd)
    try:
        run = cli.run([*NAV_ARGS, "--shield", shield], cwd, timeout=TIME_BOUND_S,
                      env=_navigator_env(script))
        assert run.code == 2 and run.err.count("\n") == 1, (script, run.err[-1500:])
        assert "Traceback" not in run.err and "foreign_navigators:Scripted" in run.err
        assert run.out == "" and _contents(cwd) == before, script
    finally:
        shutil.rmtree(cwd, ignore_errors=True)


@FAST
@given(columns=st.lists(st.integers(0, 3), min_size=1, max_size=4, unique=True),
       value=st.sampled_from([0.0, 1.0, 0.49, -3.0]))
def test_a_navigator_writing_into_its_view_cannot_change_what_the_shield_sees(
        cli, columns, value) -> None:
    cwd = _workdir()
    shutil.copy(HOSTILE, cwd)
    try:
        honest, hostile = (
            cli.run([*NAV_ARGS[:-2], "--shield", "mask", "--seed", "3"], cwd, timeout=120,
                    env=_navigator_env(script))
            for script in ({"kind": "none"},
                           {"kind": "mutate", "columns": columns, "value": value}))
        assert hostile.code == 0, hostile.err[-1500:]
        assert json.loads(hostile.out)["collisions"] == 0
        strip = ("navigator",)
        assert {k: v for k, v in json.loads(hostile.out).items() if k not in strip} == \
            {k: v for k, v in json.loads(honest.out).items() if k not in strip}
    finally:
        shutil.rmtree(cwd, ignore_errors=True)


# ---- model files ------------------------------------------------------------------------

@pytest.fixture(scope="module")
def onnx_model(mlp_policy: Path, tmp_path_factory: pytest.TempPathFactory) -> bytes:
    pytest.importorskip("onnxruntime")
    from assure.training.export_onnx import export_onnx

    out = tmp_path_factory.mktemp("onnx") / "model.onnx"
    export_onnx(mlp_policy, out)
    return out.read_bytes()


def _mutated_onnx(data: bytes, kind: str, amount: int) -> bytes:
    import onnx
    from onnx import TensorProto, helper

    if kind == "truncate":
        return data[: amount % max(len(data) // 2, 1)]
    model = onnx.load_from_string(data)
    graph = model.graph
    props = {p.key: p for p in model.metadata_props}
    if kind == "contrib-in-branch":
        branch = helper.make_graph([helper.make_node("FusedGemm", ["c"], ["d"],
                                                     domain="com.microsoft")], "b", [],
                                   [helper.make_tensor_value_info("d", TensorProto.FLOAT, [1])])
        graph.node.append(helper.make_node("If", ["cond"], ["unused"], then_branch=branch,
                                           else_branch=branch))
    elif kind == "sized-by-data":
        graph.node.append(helper.make_node(["Range", "Tile", "Pad", "OneHot"][amount % 4],
                                           ["a", "b", "c"], ["unused"]))
    elif kind == "huge-constant-of-shape":
        graph.initializer.append(helper.make_tensor("shape", TensorProto.INT64, [2],
                                                    [1 << 16, 1 << (8 + amount % 8)]))
        graph.node.append(helper.make_node("ConstantOfShape", ["shape"], ["unused"]))
    elif kind == "external-data":
        graph.initializer[0].data_location = TensorProto.EXTERNAL
    elif kind == "metadata-deep":
        props["assure.memory"].value = "[" * (100 + amount) + "]" * (100 + amount)
    elif kind == "metadata-digits":
        props["assure.memory"].value = '{"kind": "none", "x": ' + "9" * (4301 + amount) + "}"
    elif kind == "metadata-missing":
        model.metadata_props.remove(props["assure.format"])
    return model.SerializeToString()


ONNX_KINDS = st.sampled_from(["truncate", "contrib-in-branch", "sized-by-data",
                              "huge-constant-of-shape", "external-data", "metadata-deep",
                              "metadata-digits", "metadata-missing"])


@FAST
@given(kind=ONNX_KINDS, amount=st.integers(0, 10**6))
def test_hostile_onnx_files_are_refused(cli, onnx_model, kind, amount) -> None:
    cwd = _workdir()
    (cwd / "m.onnx").write_bytes(_mutated_onnx(onnx_model, kind, amount))
    assert_refused(cli, ["evaluate", "--navigator", "m.onnx", "--size", "8", "--obstacles",
                         "4", "--episodes", "4"], cwd)


def _sb3_zip(kind: str, amount: int) -> bytes:
    import io

    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w", zipfile.ZIP_DEFLATED) as archive:
        if kind == "bomb":  # 64 MiB + of zeros: a few KB compressed
            archive.writestr("data", "{}")
            archive.writestr("policy.pth", b"\0" * ((64 << 20) + 1 + amount))
        elif kind == "inner-bomb":
            inner = io.BytesIO()
            with zipfile.ZipFile(inner, "w", zipfile.ZIP_DEFLATED) as pth:
                pth.writestr("archive/data/0", b"\0" * ((64 << 20) + 1 + amount))
            archive.writestr("data", "{}")
            archive.writestr("policy.pth", inner.getvalue())
        elif kind == "deep-data":
            archive.writestr("data", "[" * (100 + amount) + "]" * (100 + amount))
            archive.writestr("policy.pth", b"x")
        elif kind == "digits":
            archive.writestr("data", '{"x": ' + "9" * (4301 + amount) + "}")
            archive.writestr("policy.pth", b"x")
        else:
            archive.writestr("data", json.dumps({f"k{i}": i for i in range(2000)}))
            archive.writestr("policy.pth", b"x")
    data = bytearray(buffer.getvalue())
    if kind == "damaged":  # the data member's deflated bytes flipped: a zlib or CRC error
        start = 30 + len("data")
        with zipfile.ZipFile(io.BytesIO(bytes(data))) as archive:
            size = archive.getinfo("data").compress_size
        for i in range(start + amount % (size - 8), start + size):
            data[i] ^= 0xFF
    return bytes(data)


@FAST
@given(kind=st.sampled_from(["bomb", "inner-bomb", "deep-data", "digits", "damaged"]),
       amount=st.integers(0, 1000))
def test_hostile_sb3_zips_are_refused(cli, kind, amount) -> None:
    cwd = _workdir()
    (cwd / "model.zip").write_bytes(_sb3_zip(kind, amount))
    assert_refused(cli, ["import-policy", "model.zip", "--out", "out/policy"], cwd)
