"""The import graph keeps the layer order of assure/layers.py: no upward import, no cycle."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

from assure.layers import LAYERS, layer_of

PACKAGE = Path(__file__).parents[1] / "assure"


def _modules(package: Path = PACKAGE) -> dict[str, Path]:
    found = {}
    for path in sorted(package.rglob("*.py")):
        parts = ("assure", *path.relative_to(package).with_suffix("").parts)
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        found[name] = path
    return found


def _imports(path: Path, modules: dict[str, Path]) -> set[str]:
    """Every assure module ``path`` imports, wherever in the file the import stands."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        names: list[str] = []
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            # ``from pkg import sub`` imports the submodule; ``from pkg import name``, pkg.
            names = [f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in modules
                     else node.module for a in node.names]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        for name in names:
            while name not in modules and "." in name:
                name = name.rsplit(".", 1)[0]
            if name in modules and name != "assure":
                out.add(name)
    return out


def import_graph(package: Path = PACKAGE) -> dict[str, set[str]]:
    modules = _modules(package)
    return {m: _imports(p, modules) - {m} for m, p in modules.items()}


def layer_violations(graph: dict[str, set[str]]) -> list[str]:
    """Imports that run upward, or sideways between two packages of one layer."""
    bad = []
    for module, targets in sorted(graph.items()):
        if module == "assure":
            continue
        for target in sorted(targets):
            mine, theirs = layer_of(module), layer_of(target)
            same_package = module.split(".")[1] == target.split(".")[1]
            if theirs > mine or (theirs == mine and not same_package):
                bad.append(f"{module} imports {target} (layer {theirs} from layer {mine})")
    return bad


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iteratively)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []
    for root in graph:
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph.get(child, ())))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    top = stack.pop()
                    on_stack.discard(top)
                    component.append(top)
                    if top == node:
                        break
                if len(component) > 1:
                    found.append(sorted(component))
    return found


def test_every_package_has_a_layer():
    tops = {m.split(".")[1] for m in _modules() if m != "assure"}
    placed = {name for layer in LAYERS for name in layer}
    assert tops - placed == set(), "add these to assure/layers.py"
    assert placed - tops == set(), "assure/layers.py names what does not exist"


def test_no_import_runs_upward_or_between_packages_of_one_layer():
    assert layer_violations(import_graph()) == []


def test_the_import_graph_has_no_cycle():
    assert cycles(import_graph()) == []


def test_an_upward_import_and_a_cycle_are_caught(tmp_path):
    """The checks can fail: a gate module importing the campaign, and a two-module circle."""
    pkg = tmp_path / "assure"
    for rel, text in {
        "__init__.py": "",
        "gate/__init__.py": "", "gate/decision.py": "from assure.campaign.run import x\n",
        "campaign/__init__.py": "",
        "campaign/run.py": "def f():\n    from assure.campaign.plan import y\n",
        "campaign/plan.py": "from assure.campaign import run\n",
        "shield/__init__.py": "", "shield/risk.py":
            "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n"
            "    from assure.evaluation.runner import R\n",
        "evaluation/__init__.py": "", "evaluation/runner.py": "",
    }.items():
        (pkg / rel).parent.mkdir(parents=True, exist_ok=True)
        (pkg / rel).write_text(text)
    graph = import_graph(pkg)
    assert layer_violations(graph) == [
        "assure.gate.decision imports assure.campaign.run (layer 14 from layer 12)",
        "assure.shield.risk imports assure.evaluation.runner (layer 7 from layer 6)",
    ]
    assert cycles(graph) == [["assure.campaign.plan", "assure.campaign.run"]]


def test_a_package_missing_from_the_layers_is_named():
    with pytest.raises(ValueError, match="assure.newthing is in no layer"):
        layer_of("assure.newthing.mod")
