"""The trace graph: hazards, FFA rows, requirements, evidence, verdicts and the argument.

Domain nodes (``kind``): function, row, hazard, requirement, evidence, verdict, input,
assumption, and ``missing`` for ids referenced but not defined. GSN nodes (``kind`` = goal,
strategy, solution, context) form a goal-structured argument over them. Edges carry a
``relation`` (row -> requirement links also say which file stated them: ``from_row``,
``from_requirement``); requirement nodes list their vacuous criteria. :func:`trace_defects`
reads only the graph, so a hand-made graph is
checked the same way as a built one.
"""

from __future__ import annotations

from pathlib import Path

import networkx as nx

from assure.fileio import input_path, sha256_file
from assure.safety.argument import add_argument
from assure.safety.evidence import EvidenceSet
from assure.safety.ffa import Ffa
from assure.safety.requirements import RequirementSet
from assure.safety.vacuity import vacuity


def build_trace_graph(
    ffa: Ffa, requirements: RequirementSet, evidence: EvidenceSet | None = None,
    root: str | Path = ".",
) -> nx.DiGraph:
    """The whole trace; ``root`` is where evidence input names resolve to files."""
    g = nx.DiGraph(system=ffa.system, has_evidence=evidence is not None)
    _add_ffa(g, ffa)
    _add_requirements(g, requirements)
    if evidence is not None:
        _add_evidence(g, evidence, Path(root))
    add_argument(g, ffa, requirements, evidence)
    return g


def ref(g: nx.DiGraph, node: str, kind: str, by: str) -> str:
    """Make sure a referenced node exists; an undefined one becomes kind ``missing``."""
    if node not in g:
        g.add_node(node, kind="missing", expected=kind, label=node.split(":", 1)[1])
    # A node made by an edge alone (an FFA row citing a requirement) has no kind yet: it is
    # missing until a definition gives it one (_add_requirements marks the rest).
    if g.nodes[node].get("kind", "missing") == "missing":
        g.nodes[node].setdefault("referenced_by", []).append(by)
    return node


def _add_ffa(g: nx.DiGraph, ffa: Ffa) -> None:
    for h in ffa.hazards:
        g.add_node(f"hazard:{h.id}", kind="hazard", label=h.name, severity=h.severity)
    for a in ffa.assumptions:
        g.add_node(f"assumption:{a.get('id', '?')}", kind="assumption", text=a.get("text", ""))
    for func, dev in ffa.rows():
        fnode, rnode = f"function:{func.id}", f"row:{dev.id}"
        g.add_node(fnode, kind="function", label=func.name)
        g.add_node(rnode, kind="row", label=f"{func.name} / {dev.guideword}",
                   hazardous=dev.hazardous, deviation=dev.deviation)
        g.add_edge(fnode, rnode, relation="has_deviation")
        if dev.hazard is not None:
            g.add_edge(rnode, ref(g, f"hazard:{dev.hazard}", "hazard", rnode), relation="leads_to")
        for req_id in dev.requirements:
            g.add_edge(rnode, f"requirement:{req_id}", relation="mitigated_by", from_row=True)


def _add_requirements(g: nx.DiGraph, reqs: RequirementSet) -> None:
    for req in reqs.requirements:
        node = f"requirement:{req.id}"
        g.add_node(node, kind="requirement", label=req.id, required=req.required,
                   statement=req.statement, verification=list(req.verification),
                   n_criteria=len(req.criteria),
                   vacuous=[(c.id, why) for c in req.criteria for why in vacuity(c)])
        for row in req.ffa_rows:
            g.add_edge(ref(g, f"row:{row}", "row", node), node, relation="mitigated_by",
                       from_requirement=True)
        for parent in req.derived_from:
            g.add_edge(node, ref(g, f"requirement:{parent}", "requirement", node),
                       relation="derived_from")
    # Rows may cite requirement ids that no requirement defines: mark those missing.
    for node, data in list(g.nodes(data=True)):
        if node.startswith("requirement:") and "kind" not in data:
            g.nodes[node].update(kind="missing", expected="requirement",
                                 label=node.split(":", 1)[1],
                                 referenced_by=sorted(g.predecessors(node)))


def _add_evidence(g: nx.DiGraph, evidence: EvidenceSet, root: Path) -> None:
    for name, digest in evidence.inputs.items():
        path = input_path(name, root)
        current = sha256_file(path) if not name.startswith("suite:") and path.is_file() else None
        g.add_node(f"input:{name}", kind="input", recorded=digest, current=current,
                   checkable=not name.startswith("suite:"), path=name)
    for rv in evidence.requirements:
        rnode = ref(g, f"requirement:{rv.id}", "requirement", f"evidence for {rv.id}")
        vnode = f"verdict:{rv.id}"
        g.add_node(vnode, kind="verdict", verdict=rv.verdict, required=rv.required)
        g.add_edge(rnode, vnode, relation="has_verdict")
        for item in rv.items:
            enode = f"evidence:{item.id}"
            g.add_node(enode, kind="evidence", verdict=item.verdict, sentence=item.sentence)
            g.add_edge(rnode, enode, relation="verified_by")
            g.add_edge(enode, vnode, relation="supports")
            for name in item.inputs:
                g.add_edge(enode, ref(g, f"input:{name}", "input", enode), relation="rests_on")


def nodes_of(g: nx.DiGraph, kind: str) -> list[str]:
    """Nodes of one kind, sorted."""
    return sorted(n for n, k in g.nodes(data="kind") if k == kind)


def trace_defects(graph: nx.DiGraph) -> list[str]:
    """Every defect of the trace, one clear sentence each (empty: the trace is sound)."""
    return (_unmitigated(graph) + _one_way(graph) + _dangling(graph) + _cycles(graph)
            + _vacuous(graph)
            + (_unevidenced(graph) + stale_evidence(graph) if graph.graph.get("has_evidence")
               else []))


def _targets(g: nx.DiGraph, node: str, relation: str) -> list[str]:
    return [t for t in g.successors(node) if g.edges[node, t].get("relation") == relation]


def _unmitigated(g: nx.DiGraph) -> list[str]:
    out = []
    for row in nodes_of(g, "row"):
        if not g.nodes[row].get("hazardous"):
            continue
        reqs = [t for t in _targets(g, row, "mitigated_by") if g.nodes[t]["kind"] == "requirement"]
        if not reqs:
            hazards = ", ".join(t.split(":", 1)[1] for t in _targets(g, row, "leads_to"))
            out.append(f"hazardous deviation without requirement: FFA row {_id(row)} "
                       f"({g.nodes[row]['label']}) leads to {hazards} but no requirement "
                       "answers it; derive one and list it under the row's requirements")
    return out


def _one_way(g: nx.DiGraph) -> list[str]:
    """Row/requirement links stated on one side only: the two files disagree."""
    out = []
    for a, b, data in sorted(g.edges(data=True)):
        if data.get("relation") != "mitigated_by" or "missing" in (g.nodes[a].get("kind"),
                                                                     g.nodes[b].get("kind")):
            continue
        if not data.get("from_row"):
            out.append(f"one-way trace link: requirement {_id(b)} cites FFA row {_id(a)}, but "
                       f"the row does not list {_id(b)}; add it to the row's requirements")
        elif not data.get("from_requirement"):
            out.append(f"one-way trace link: FFA row {_id(a)} lists requirement {_id(b)}, but "
                       f"{_id(b)} does not cite the row; add it to its ffa_rows")
    return out


def _dangling(g: nx.DiGraph) -> list[str]:
    out = []
    for node in nodes_of(g, "missing"):
        who = ", ".join(sorted({_id(b) for b in g.nodes[node].get("referenced_by", [])}))
        out.append(f"dangling reference: {g.nodes[node]['expected']} '{_id(node)}' is cited by "
                   f"{who} but not defined; define it or correct the id")
    return out


def _cycles(g: nx.DiGraph) -> list[str]:
    out = []
    for cycle in nx.simple_cycles(g):
        path = " -> ".join(_id(n) for n in [*cycle, cycle[0]])
        out.append(f"cycle: {path}; a requirement or goal cannot support itself, break the loop")
    return sorted(out)


def _vacuous(g: nx.DiGraph) -> list[str]:
    """Criteria no result could fail, or that would hold on zero runs or trials."""
    return [f"vacuous criterion: {crit} ({_id(req)}): {why}"
            for req in nodes_of(g, "requirement")
            for crit, why in g.nodes[req].get("vacuous", [])]


def _unevidenced(g: nx.DiGraph) -> list[str]:
    out = []
    for req in nodes_of(g, "requirement"):
        items = [t for t in _targets(g, req, "verified_by")]
        if not any(g.nodes[i].get("verdict") in ("holds", "fails") for i in items):
            how = ", ".join(g.nodes[req].get("verification", [])) or "unstated"
            what = "no acceptance criteria" if not g.nodes[req].get("n_criteria") else (
                "no campaign result for its criteria")
            out.append(f"requirement without evidence: {_id(req)} ({how}) has {what}; "
                       "run the checks that verify it or record its evidence")
    return out


def stale_evidence(g: nx.DiGraph) -> list[str]:
    """The stale-evidence defects alone: inputs changed or gone since the evidence was made."""
    out = []
    for node in nodes_of(g, "input"):
        data = g.nodes[node]
        if not data.get("checkable"):
            continue
        if data.get("current") is None:
            out.append(f"stale evidence: input {_id(node)} is no longer at {data['path']}; "
                       "re-run the campaign")
        elif data["current"] != data["recorded"]:
            out.append(f"stale evidence: input {_id(node)} changed since the evidence was made "
                       f"(sha256 {data['recorded'][:12]} then, {data['current'][:12]} now); "
                       "re-run the campaign")
    return out


_stale = stale_evidence
"""Old private name, kept for callers that used it."""


def _id(node: str) -> str:
    return node.split(":", 1)[1] if ":" in node else node
