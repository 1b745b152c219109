"""Run an exported policy with onnxruntime: ``--navigator path/to/model.onnx``.

The file is refused, with one line naming it and the fix, unless its metadata says it was
made for the Grid-World (observation [6], actions N, E, S, W), its graph's inputs and
outputs have the shapes that metadata implies, it holds its weights inside (no external
data files: a path in a model must not read files beside it) and uses only standard ONNX
operators. When the sidecar manifest is there, the file's sha256 must match it.
Runs batched like the torch path, one thread (the policies are tiny).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from assure.errors import InputError, IntegrityError
from assure.inputs import parse_json, read_bytes
from assure.navigators import onnx_format as fmt
from assure.navigators.base import Navigator
from assure.world.gridbatch import View

OBSERVATION_SHAPE = [6]
ACTIONS = ["N", "E", "S", "W"]
STANDARD_DOMAINS = ("", "ai.onnx")
SIZED_BY_DATA = frozenset({"Range", "Tile", "Resize", "Upsample", "Pad", "OneHot",
                           "CenterCropPad", "Col2Im"})
"""Operators whose output size is a value the graph computes: refused (none is needed)."""
SIZED_BY_SHAPE = frozenset({"ConstantOfShape", "Expand"})
"""Operators whose output size is a shape tensor: allowed with a constant, bounded shape."""
MAX_ONNX_ELEMENTS = 1 << 24
"""Most elements one such operator may allocate (64 MiB of float32)."""


class OnnxNavigator(Navigator):
    """An ONNX policy; memory (h, c) as float32 arrays (1, B, hidden), or None."""

    stochastic = True

    def __init__(self, session: Any, metadata: dict[str, Any], name: str, sha256: str) -> None:
        self.session = session
        self.metadata = metadata
        self.name = name
        self.sha256 = sha256
        memory = metadata["assure.memory"]
        self.hidden = int(memory["hidden_size"]) if memory.get("kind") == "lstm" else 0
        import onnxruntime

        self.run_options = onnxruntime.RunOptions()
        self.run_options.log_severity_level = 4

    def cancel(self) -> None:
        """Stop the graph running now (the time bound of assure.navigators.bound): a
        graph runs in C, out of reach of Python's signals."""
        self.run_options.terminate = True

    def initial_state(self, n: int, view: View) -> Any:
        if not self.hidden:
            return None
        zeros = np.zeros((1, n, self.hidden), dtype=np.float32)
        return zeros, zeros.copy()

    def reset_state(self, state: Any, index: np.ndarray, view: View) -> Any:
        if not self.hidden:
            return state
        h, c = state[0].copy(), state[1].copy()
        h[:, np.atleast_1d(index)] = 0.0
        c[:, np.atleast_1d(index)] = 0.0
        return h, c

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        feed = {fmt.OBS: np.ascontiguousarray(view.obs, dtype=np.float32)}
        if not self.hidden:
            (probs,) = self.session.run([fmt.PROBS], feed, self.run_options)
            return probs.astype(np.float64), state
        feed[fmt.H], feed[fmt.C] = state
        probs, h, c = self.session.run([fmt.PROBS, fmt.H_OUT, fmt.C_OUT], feed,
                                       self.run_options)
        return probs.astype(np.float64), (h, c)


def load_onnx_navigator(path: str | Path) -> OnnxNavigator:
    """The checked ONNX policy at ``path`` (not yet contract-checked)."""
    path = Path(path)
    onnx, ort = _modules(path)
    data = read_bytes(path, "ONNX model")
    sha256 = _sha256(data)
    try:
        model = onnx.load_from_string(data)
    except Exception:  # onnx raises DecodeError and others: the file is not a model
        raise IntegrityError(f"{path}: not an ONNX model; export one with assure export "
                             "POLICY --onnx OUT.onnx") from None
    metadata = read_metadata(model, path)
    _check_self_contained(model, path)
    _check_graph(model, metadata, path)
    _check_sidecar(path, sha256)
    options = ort.SessionOptions()
    options.intra_op_num_threads = options.inter_op_num_threads = 1
    options.log_severity_level = 4
    try:
        session = ort.InferenceSession(data, options, providers=["CPUExecutionProvider"])
    except Exception as exc:  # onnxruntime's own errors: the graph does not run
        raise IntegrityError(f"{path}: onnxruntime cannot run it ({str(exc)[:200]}); "
                             "re-export it with assure export") from None
    return OnnxNavigator(session, metadata, str(path), sha256)


def _modules(path: Path) -> tuple[Any, Any]:
    try:
        import onnx
        import onnxruntime
    except ImportError:
        raise InputError(f"navigator {path}: onnx and onnxruntime are not installed; "
                         f"{fmt.INSTALL}") from None
    # Its C log lines would break the one line: warnings (an unused initializer) and errors
    # too (a graph stopped by the time bound logs one as it raises; the raise is reported).
    onnxruntime.set_default_logger_severity(4)
    return onnx, onnxruntime


def _sha256(data: bytes) -> str:
    import hashlib

    return hashlib.sha256(data).hexdigest()


def read_metadata(model: Any, path: Path) -> dict[str, Any]:
    """The assure metadata, each value parsed; IntegrityError naming a missing or bad key."""
    props = {p.key: p.value for p in model.metadata_props}
    fix = "export it with assure export POLICY --onnx OUT.onnx"
    missing = [k for k in fmt.KEYS if k not in props]
    if missing:
        raise IntegrityError(f"{path}: metadata lacks {', '.join(missing)}; not an assure "
                             f"export, so nothing says it fits the Grid-World: {fix}")
    try:
        meta = {k: parse_json(props[k], f"{path}: metadata {k}") for k in fmt.KEYS}
    except InputError as exc:
        raise IntegrityError(f"{exc}; {fix}") from None
    if meta["assure.format"] != fmt.FORMAT:
        raise IntegrityError(f"{path}: metadata format {meta['assure.format']!r} unknown; "
                             f"expected {fmt.FORMAT}: {fix}")
    obs = meta["assure.observation"]
    if not isinstance(obs, dict) or obs.get("shape") != OBSERVATION_SHAPE:
        raise IntegrityError(f"{path}: metadata observation {obs!r} is not the Grid-World's "
                             f"shape {OBSERVATION_SHAPE}; this model was made for another world")
    if meta["assure.actions"] != ACTIONS:
        raise IntegrityError(f"{path}: metadata actions {meta['assure.actions']!r} are not "
                             f"the Grid-World's {ACTIONS}; this model was made for another world")
    memory = meta["assure.memory"]
    hidden = memory.get("hidden_size") if isinstance(memory, dict) else None
    if not isinstance(memory, dict) or memory.get("kind") not in ("none", "lstm") or (
            memory["kind"] == "lstm" and not (isinstance(hidden, int) and 1 <= hidden <= 4096)):
        raise IntegrityError(f"{path}: metadata memory {memory!r}: give kind none, or lstm "
                             f"with hidden_size 1..4096; {fix}")
    return meta


def _graphs(graph: Any) -> Any:
    """``graph`` and every graph nested in it (the branches of ``If``, the bodies of
    ``Loop`` and ``Scan``, at any depth): a check of the top level alone is passed by
    hiding the node one level down."""
    from onnx import AttributeProto

    stack = [graph]
    while stack:
        current = stack.pop()
        yield current
        for node in current.node:
            for attr in node.attribute:
                if attr.type == AttributeProto.GRAPH:
                    stack.append(attr.g)
                elif attr.type == AttributeProto.GRAPHS:
                    stack.extend(attr.graphs)


def _check_self_contained(model: Any, path: Path) -> None:
    """Weights inside the file, standard operators only, in every graph and subgraph."""
    from onnx import TensorProto

    for graph in _graphs(model.graph):
        _check_graph_contained(graph, path, TensorProto.EXTERNAL)


def _check_graph_contained(graph: Any, path: Path, external: int) -> None:
    tensors = [*graph.initializer, *(a.t for n in graph.node for a in n.attribute
                                     if a.HasField("t"))]
    for tensor in tensors:
        if tensor.data_location == external:
            raise IntegrityError(f"{path}: weight {tensor.name!r} is stored in an external "
                                 "file; refusing to read files a model names: re-export it "
                                 "with the weights inside")
    for node in graph.node:
        if node.domain not in STANDARD_DOMAINS:
            raise IntegrityError(f"{path}: operator {node.op_type!r} of domain "
                                 f"{node.domain!r} is not standard ONNX; re-export with "
                                 "standard operators only")
        if node.op_type in SIZED_BY_DATA:
            raise IntegrityError(f"{path}: operator {node.op_type!r} sizes its output by a "
                                 "value computed at run time (a small file could claim "
                                 "gigabytes per call); a navigator policy needs none: "
                                 "re-export it with assure export")
        if node.op_type in SIZED_BY_SHAPE:
            _check_allocation(node, graph, path)


def _check_allocation(node: Any, graph: Any, path: Path) -> None:
    """ConstantOfShape and Expand: the shape a constant, its element count bounded."""
    from onnx import numpy_helper

    shape_name = node.input[-1] if node.op_type == "Expand" else node.input[0]
    constants = {t.name: t for t in graph.initializer}
    constants.update({o: a.t for n in graph.node if n.op_type == "Constant"
                      for o in n.output for a in n.attribute if a.name == "value"})
    if shape_name not in constants:
        raise IntegrityError(f"{path}: operator {node.op_type!r} takes its shape from a value "
                             "computed at run time; give it a constant shape (re-export it)")
    dims = numpy_helper.to_array(constants[shape_name]).astype(np.float64).ravel()
    count = float(np.prod(np.abs(dims))) if dims.size else 1.0
    if count > MAX_ONNX_ELEMENTS:
        raise IntegrityError(f"{path}: operator {node.op_type!r} allocates {count:.3g} elements "
                             f"per call, beyond the limit of {MAX_ONNX_ELEMENTS:,} "
                             "(docs/limits.md); re-export it")


def _check_graph(model: Any, metadata: dict[str, Any], path: Path) -> None:
    """Inputs and outputs by name and shape, as the metadata's memory implies."""
    memory = metadata["assure.memory"]
    hidden = memory.get("hidden_size") if memory["kind"] == "lstm" else None
    want_in = {fmt.OBS: ["batch", 6]}
    want_out = {fmt.PROBS: ["batch", 4]}
    if hidden:
        want_in.update({fmt.H: [1, "batch", hidden], fmt.C: [1, "batch", hidden]})
        want_out.update({fmt.H_OUT: [1, "batch", hidden], fmt.C_OUT: [1, "batch", hidden]})
    initializers = {t.name for t in model.graph.initializer}
    inputs = [v for v in model.graph.input if v.name not in initializers]
    for kind, values, want in (("input", inputs, want_in),
                               ("output", model.graph.output, want_out)):
        got = {v.name: _shape(v) for v in values}
        if set(got) != set(want):
            raise IntegrityError(f"{path}: graph {kind}s {sorted(got)} are not "
                                 f"{sorted(want)} (memory {memory['kind']}); re-export it")
        for name, shape in want.items():
            if not _fits(got[name], shape):
                raise IntegrityError(f"{path}: {kind} {name!r} has shape {got[name]}, not "
                                     f"{shape}; export a graph for the Grid-World's "
                                     "observation (6) and actions (4)")


def _shape(value: Any) -> list[Any]:
    dims = value.type.tensor_type.shape.dim
    return [d.dim_value if d.HasField("dim_value") else (d.dim_param or "?") for d in dims]


def _fits(got: list[Any], want: list[Any]) -> bool:
    """Fixed dimensions equal; ``batch`` any symbolic dimension."""
    if len(got) != len(want):
        return False
    pairs = zip(got, want, strict=True)
    return all(isinstance(w, str) and isinstance(g, str) or g == w for g, w in pairs)


def _check_sidecar(path: Path, sha256: str) -> None:
    """The sidecar's recorded sha256 is the file's (when there is a sidecar)."""
    sidecar = fmt.sidecar_path(path)
    if not sidecar.is_file():
        return
    try:
        record = parse_json(read_bytes(sidecar, "ONNX sidecar manifest"), str(sidecar))
    except InputError:
        record = None
    if not isinstance(record, dict) or record.get("format") != fmt.SIDECAR_FORMAT:
        raise IntegrityError(f"{sidecar}: not an {fmt.SIDECAR_FORMAT} manifest; re-export "
                             "the model or remove the file")
    if record.get("onnx_sha256") != sha256:
        raise IntegrityError(f"{path}: sha256 does not match {sidecar.name} (tampered or "
                             "truncated); restore the file or re-export it")
