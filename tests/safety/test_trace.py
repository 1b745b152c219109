"""Each trace-graph defect is found on a hand-made broken case, and a sound case has none."""

from __future__ import annotations

from pathlib import Path

from assure.fileio import sha256_file
from assure.safety import (
    build_trace_graph,
    check_requirements,
    default_ffa_path,
    default_requirements_path,
    load_ffa,
    load_requirements,
    trace_defects,
)
from assure.safety.evidence import EvidenceItem, EvidenceSet, RequirementVerdict
from assure.safety.ffa import Ffa
from assure.safety.requirements import RequirementSet


def ffa(rows_reqs: dict[str, list[str]] | None = None) -> Ffa:
    """One function, three rows; FFA-2 and FFA-3 are hazardous."""
    reqs = {"FFA-1": [], "FFA-2": ["REQ-A"], "FFA-3": ["REQ-A"]} | (rows_reqs or {})
    rows = [
        {"id": "FFA-1", "guideword": "not provided", "deviation": "d", "effects": "e",
         "severity": "none", "requirements": reqs["FFA-1"]},
        {"id": "FFA-2", "guideword": "provided when not required", "deviation": "d",
         "effects": "e", "hazard": "H-X", "severity": "catastrophic",
         "requirements": reqs["FFA-2"]},
        {"id": "FFA-3", "guideword": "provided incorrectly", "deviation": "d", "effects": "e",
         "hazard": "H-X", "severity": "catastrophic", "requirements": reqs["FFA-3"]},
    ]
    return Ffa.model_validate({
        "system": "s", "hazards": [{"id": "H-X", "name": "crash", "severity": "catastrophic"}],
        "functions": [{"id": "F-MOVE", "name": "Move", "allocated_to": "platform",
                       "deviations": rows}]})


def requirements(*reqs: dict) -> RequirementSet:
    base = {"statement": "s", "rationale": "r", "verification": ["test"], "required": True}
    default = ({"id": "REQ-A", "ffa_rows": ["FFA-2", "FFA-3"]},)
    return RequirementSet.model_validate(
        {"requirements": [base | r for r in (reqs or default)]})


def evidence(verdicts: dict[str, str], inputs: dict[str, str] | None = None) -> EvidenceSet:
    reqs = tuple(
        RequirementVerdict(rid, v, True, "s", (EvidenceItem(f"{rid}.1", rid, f"{rid}.1", "value",
                                                            v, "x", inputs=inputs or {}),))
        for rid, v in verdicts.items())
    return EvidenceSet(reqs, inputs or {}, "test", "2026-01-01T00:00:00+00:00")


def test_sound_trace_has_no_defect() -> None:
    graph = build_trace_graph(ffa(), requirements(), evidence({"REQ-A": "holds"}))
    assert trace_defects(graph) == []


def test_shipped_data_traces_cleanly_before_any_evidence() -> None:
    graph = build_trace_graph(load_ffa(default_ffa_path()),
                              load_requirements(default_requirements_path()))
    assert trace_defects(graph) == []
    kinds = {k for _, k in graph.nodes(data="kind")}
    assert {"hazard", "row", "requirement", "goal", "strategy", "context"} <= kinds


def test_hazardous_deviation_without_requirement() -> None:
    broken = ffa({"FFA-3": []})
    reqs = requirements({"id": "REQ-A", "ffa_rows": ["FFA-2"]})
    defects = trace_defects(build_trace_graph(broken, reqs))
    assert len(defects) == 1
    assert defects[0].startswith("hazardous deviation without requirement: FFA row FFA-3")


def test_requirement_without_evidence() -> None:
    reqs = requirements({"id": "REQ-A", "ffa_rows": ["FFA-2", "FFA-3"]},
                        {"id": "REQ-B", "ffa_rows": ["FFA-2"]})
    rows = ffa({"FFA-2": ["REQ-A", "REQ-B"]})
    defects = trace_defects(build_trace_graph(rows, reqs, evidence({"REQ-A": "holds",
                                                                    "REQ-B": "no-evidence"})))
    assert len(defects) == 1 and defects[0].startswith("requirement without evidence: REQ-B")


def test_dangling_references() -> None:
    reqs = requirements({"id": "REQ-A", "ffa_rows": ["FFA-2", "FFA-3", "FFA-9"]})
    cited = ffa({"FFA-2": ["REQ-A", "REQ-Z"]})
    defects = trace_defects(build_trace_graph(cited, reqs))
    assert any("dangling reference: row 'FFA-9' is cited by REQ-A" in d for d in defects)
    assert any("dangling reference: requirement 'REQ-Z' is cited by FFA-2" in d for d in defects)
    unknown = trace_defects(build_trace_graph(ffa(), requirements(),
                                              evidence({"REQ-A": "holds", "REQ-Q": "holds"})))
    assert any("requirement 'REQ-Q'" in d for d in unknown)


def test_cycle_in_requirement_hierarchy() -> None:
    reqs = requirements({"id": "REQ-A", "ffa_rows": ["FFA-2", "FFA-3"], "derived_from": ["REQ-B"]},
                        {"id": "REQ-B", "ffa_rows": ["FFA-2"], "derived_from": ["REQ-A"]})
    defects = trace_defects(build_trace_graph(ffa(), reqs))
    cycles = [d for d in defects if d.startswith("cycle:")]
    assert cycles and all("REQ-A" in d and "REQ-B" in d for d in cycles)


def test_stale_evidence(tmp_path: Path) -> None:
    policy = tmp_path / "policies" / "p" / "model.bin"
    policy.parent.mkdir(parents=True)
    policy.write_bytes(b"weights v1")
    inputs = {"policies/p/model.bin": sha256_file(policy), "suite:edge-cases": "e" * 64}
    ev = evidence({"REQ-A": "holds"}, inputs)
    assert trace_defects(build_trace_graph(ffa(), requirements(), ev, root=tmp_path)) == []
    policy.write_bytes(b"weights v2")
    changed = trace_defects(build_trace_graph(ffa(), requirements(), ev, root=tmp_path))
    assert len(changed) == 1 and changed[0].startswith(
        "stale evidence: input policies/p/model.bin changed")
    policy.unlink()
    gone = trace_defects(build_trace_graph(ffa(), requirements(), ev, root=tmp_path))
    assert len(gone) == 1 and "no longer at" in gone[0]


def test_argument_links_goals_to_evidence() -> None:
    reqs = load_requirements(default_requirements_path())
    ev = check_requirements(reqs, {"coverage": {"percent": 100.0}})
    g = build_trace_graph(load_ffa(default_ffa_path()), reqs, ev)
    assert g.nodes["gsn:G-REQ-006"]["verdict"] == "holds"
    solutions = [t for t in g.successors("gsn:G-REQ-006") if g.nodes[t]["kind"] == "solution"]
    assert solutions and g.has_edge(solutions[0], "evidence:REQ-006.1")
    assert g.nodes["gsn:G-REQ-011"]["undeveloped"] is True


def test_shipped_links_are_two_way() -> None:
    ffa_data = load_ffa(default_ffa_path())
    reqs = load_requirements(default_requirements_path())
    from_rows = {(r, d.id) for _, d in ffa_data.rows() for r in d.requirements}
    from_reqs = {(q.id, row) for q in reqs.requirements for row in q.ffa_rows}
    assert from_rows == from_reqs


def test_one_way_links_are_defects() -> None:
    one_way = ffa({"FFA-3": []})  # REQ-A still cites FFA-3
    defects = trace_defects(build_trace_graph(one_way, requirements()))
    assert defects == ["one-way trace link: requirement REQ-A cites FFA row FFA-3, but the row "
                       "does not list REQ-A; add it to the row's requirements"]
    reqs = requirements({"id": "REQ-A", "ffa_rows": ["FFA-2"]})
    defects = trace_defects(build_trace_graph(ffa(), reqs))
    assert len(defects) == 1 and "FFA row FFA-3 lists requirement REQ-A" in defects[0]


def test_derived_from_a_requirement_only_the_ffa_cites_is_a_defect_not_a_crash() -> None:
    # FFA-2 cites REQ-Z, which no requirement defines; REQ-A derives from it. The graph held
    # REQ-Z as an edge end without a kind, and the trace used to raise KeyError: 'kind'.
    reqs = requirements({"id": "REQ-A", "ffa_rows": ["FFA-2", "FFA-3"],
                         "derived_from": ["REQ-Z"]})
    defects = trace_defects(build_trace_graph(ffa({"FFA-2": ["REQ-A", "REQ-Z"]}), reqs))
    dangling = [d for d in defects if "requirement 'REQ-Z'" in d]
    assert len(dangling) == 1 and "FFA-2" in dangling[0] and "REQ-A" in dangling[0]


def test_requirements_check_names_the_missing_parent_in_one_line(tmp_path: Path,
                                                                 run_cli) -> None:
    import yaml

    data = yaml.safe_load(default_requirements_path().read_text())
    data["requirements"] = [r for r in data["requirements"] if r["id"] != "REQ-001"]
    path = tmp_path / "no-req-001.yaml"
    path.write_text(yaml.safe_dump(data))
    found = run_cli("requirements", "check", str(path))
    assert "Traceback" not in found.err and "KeyError" not in found.err
    assert "dangling reference: requirement 'REQ-001'" in found.out
