"""A goal-structured (GSN-style) argument over the trace: goals, strategies, solutions, context.

G0 "the recommender is acceptably safe" is argued over each FFA hazard (S0); each hazard goal
is argued over the requirements derived from the rows that lead to it; each requirement goal
is supported by its evidence items (solutions) and by the goals of requirements derived from
it. A requirement goal without solutions is *undeveloped*.
"""

from __future__ import annotations

import networkx as nx

from assure.safety.evidence import EvidenceSet
from assure.safety.ffa import Ffa
from assure.safety.requirements import RequirementSet

TOP = "gsn:G0"


def add_argument(
    g: nx.DiGraph, ffa: Ffa, reqs: RequirementSet, evidence: EvidenceSet | None
) -> None:
    """Add the GSN nodes and their links to the domain nodes already in ``g``."""
    _node(g, TOP, "goal", f"The navigation recommender is acceptably safe to operate "
          f"({ffa.system})", level=0)
    _context(g, "gsn:C-FFA", f"Hazards identified by FFA: {len(ffa.functions)} functions x "
             f"{len(ffa.guidewords)} guidewords", TOP)
    for a in ffa.assumptions:
        _context(g, f"gsn:{a.get('id', 'A-?')}", a.get("text", ""), TOP, kind="assumption")
    _node(g, "gsn:S0", "strategy", "Argument over each hazard identified by the FFA", level=1)
    g.add_edge(TOP, "gsn:S0", relation="supported_by")
    for h in ffa.hazards:
        _hazard_branch(g, ffa, h.id, h.name)
    for req in reqs.requirements:
        _requirement_goal(g, req.id, req.statement)
        for parent in req.derived_from:
            if f"gsn:G-{parent}" in g:
                g.add_edge(f"gsn:G-{parent}", f"gsn:G-{req.id}", relation="supported_by")
    if evidence is not None:
        _solutions(g, evidence)
    for node in [n for n, k in g.nodes(data="kind") if k == "goal"]:
        g.nodes[node]["undeveloped"] = not any(
            g.edges[node, t]["relation"] == "supported_by" for t in g.successors(node))


def _node(g: nx.DiGraph, node: str, kind: str, text: str, level: int, **extra: object) -> None:
    g.add_node(node, kind=kind, text=text, level=level, **extra)


def _context(g: nx.DiGraph, node: str, text: str, of: str, kind: str = "context") -> None:
    _node(g, node, "context", text, level=0, role=kind)
    g.add_edge(of, node, relation="in_context_of")


def _hazard_branch(g: nx.DiGraph, ffa: Ffa, hazard_id: str, name: str) -> None:
    goal, strat = f"gsn:G-{hazard_id}", f"gsn:S-{hazard_id}"
    _node(g, goal, "goal", f"Hazard '{name}' is acceptably mitigated", level=2)
    g.add_edge("gsn:S0", goal, relation="supported_by")
    g.add_edge(goal, f"hazard:{hazard_id}", relation="about")
    rows = [d for _, d in ffa.rows() if d.hazard == hazard_id]
    _node(g, strat, "strategy", f"Argument over the requirements derived from the {len(rows)} "
          f"FFA rows leading to '{name}'", level=3)
    g.add_edge(goal, strat, relation="supported_by")
    for req_id in sorted({r for d in rows for r in d.requirements}):
        g.add_edge(strat, f"gsn:G-{req_id}", relation="supported_by")


def _requirement_goal(g: nx.DiGraph, req_id: str, statement: str) -> None:
    node = f"gsn:G-{req_id}"
    _node(g, node, "goal", f"{req_id} holds: {statement}", level=4, requirement=req_id)
    g.add_edge(node, f"requirement:{req_id}", relation="about")


def _solutions(g: nx.DiGraph, evidence: EvidenceSet) -> None:
    for rv in evidence.requirements:
        goal = f"gsn:G-{rv.id}"
        if goal not in g:
            continue
        g.nodes[goal]["verdict"] = rv.verdict
        for item in rv.items:
            sol = f"gsn:Sn-{item.id}"
            _node(g, sol, "solution", item.sentence, level=5, verdict=item.verdict,
                  item=item.id)
            g.add_edge(goal, sol, relation="supported_by")
            g.add_edge(sol, f"evidence:{item.id}", relation="cites")
