"""The report renders from a small real results set: parses, self-contained, every verdict."""

from __future__ import annotations

import json
import re
from html.parser import HTMLParser
from pathlib import Path

import pytest

from assure.evaluation.metrics import summarize
from assure.evaluation.runner import evaluate_config
from assure.navigators.registry import make_navigator
from assure.report import render_report
from assure.results import RESULTS_FORMAT
from assure.safety import (
    check_requirements,
    default_ffa_path,
    default_requirements_path,
    load_ffa,
    load_requirements,
    write_evidence,
)
from assure.safety.evidence import CampaignEvidence
from assure.world.sampling import sample_layouts

SECTIONS = ("verdict", "paper-tables", "lengths", "training", "shield", "faults", "coverage",
            "counterexamples", "distinctness", "ffa", "matrix", "evidence", "argument", "inputs")


class Collector(HTMLParser):
    """Every start tag's attributes, the ids, and whether the tags balance."""

    VOID = {"meta", "br", "img", "input", "link", "hr", "path", "rect", "circle", "polygon",
            "use", "line", "polyline", "ellipse", "stop"}

    def __init__(self) -> None:
        super().__init__()
        self.attrs: list[tuple[str, str, str]] = []
        self.ids: list[str] = []
        self.stack: list[str] = []

    def handle_starttag(self, tag, attrs) -> None:
        for name, value in attrs:
            self.attrs.append((tag, name, value or ""))
            if name == "id":
                self.ids.append(value or "")
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_startendtag(self, tag, attrs) -> None:
        for name, value in attrs:
            self.attrs.append((tag, name, value or ""))
            if name == "id":
                self.ids.append(value or "")

    def handle_endtag(self, tag) -> None:
        if tag in self.VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            raise AssertionError(f"unbalanced </{tag}> (open: {self.stack[-3:]})")
        self.stack.pop()


def real_results() -> dict:
    """Real heuristic runs on two tiny 'paper' configurations plus a falsification-like gallery."""
    nav = make_navigator("heuristic")
    runs = []
    for size, k in [(8, 6), (10, 20)]:
        result = evaluate_config(nav, size, k, 120, seed=3)
        run = summarize(result) | {"kind": "paper", "suite": f"paper-{size}-{k}", "size": size,
                                   "n_obstacles": k, "shield": "off", "fault": "none",
                                   "lengths": result.columns["steps"].tolist(),
                                   "outcomes": result.columns["outcome"].tolist()}
        runs.append(run)
    gallery = [lay.to_dict() for lay in sample_layouts((6, 6), 5, 3, seed=1).layouts()]
    return {"format": RESULTS_FORMAT, "campaign": "report-test", "runs": runs,
            "distinctness": None, "coverage": {"counts": {
                "family = maze": 3, "family = spiral": 0, "density in [0, 0.2)": 5}},
            "falsification": {"runs": [], "counterexamples": gallery, "complete": True},
            "training": [], "faults": [],
            "inputs": {"scenarios/campaign.yaml": "0" * 64}, "code_version": "test"}


@pytest.fixture(scope="module")
def rendered(tmp_path_factory) -> tuple[str, dict, object]:
    results = real_results()
    reqs = load_requirements(default_requirements_path())
    evidence = check_requirements(reqs, results)
    out = tmp_path_factory.mktemp("report") / "report.html"
    render_report(results, evidence, load_ffa(default_ffa_path()), reqs, out)
    return out.read_text(encoding="utf-8"), results, evidence


def test_html_parses_and_balances(rendered) -> None:
    html, _, _ = rendered
    parser = Collector()
    parser.feed(html)
    parser.close()
    assert html.startswith("<!DOCTYPE html>") and parser.stack == []
    assert all(f"{s}" in parser.ids for s in SECTIONS)
    assert len(parser.ids) == len(set(parser.ids)), "duplicate element ids"


def test_no_external_url(rendered) -> None:
    html, _, _ = rendered
    parser = Collector()
    parser.feed(html)
    refs = [(t, n, v) for t, n, v in parser.attrs if n in ("src", "href", "xlink:href")]
    assert refs, "expected internal links"
    assert not [r for r in refs if re.match(r"\s*(https?:)?//", r[2])]
    assert "<link" not in html and "<script" not in html and "@import" not in html


def test_internal_links_resolve(rendered) -> None:
    html, _, _ = rendered
    parser = Collector()
    parser.feed(html)
    targets = {v[1:] for _, n, v in parser.attrs if n in ("href", "xlink:href")
               and v.startswith("#")}
    assert targets <= set(parser.ids), sorted(targets - set(parser.ids))[:5]


def test_every_requirement_appears_with_its_verdict(rendered) -> None:
    html, _, evidence = rendered
    reqs = load_requirements(default_requirements_path())
    for req in reqs.requirements:
        verdict = evidence.get(req.id).verdict
        row = (f'<a href="#req-{req.id}">{req.id}</a></td><td><span class="badge {verdict}">'
               f"{verdict}</span>")
        assert row in html, req.id
        assert f'id="req-{req.id}"' in html


def test_ours_beside_the_papers(rendered) -> None:
    html, results, _ = rendered
    assert "paper: ppo-lstm-8" in html and "assure: heuristic (off)" in html
    assert "10/20" in html  # our configuration column
    ours = results["runs"][0]
    assert f"{ours['successes']}/{ours['episodes']}" in html
    assert html.count('<svg class="grid"') == 3  # the counterexample gallery
    assert "Uncovered: family: spiral" in html


def test_missing_inputs_render_no_evidence_yet(tmp_path: Path) -> None:
    reqs = load_requirements(default_requirements_path())
    out = render_report({}, None, load_ffa(default_ffa_path()), reqs, tmp_path / "r.html")
    html = out.read_text(encoding="utf-8")
    for section in ("paper-tables", "lengths", "training", "shield", "faults", "coverage",
                    "counterexamples", "distinctness", "inputs"):
        body = html.split(f'<section id="{section}">')[1].split("</section>")[0]
        assert "no evidence yet" in body, section
    for req in reqs.requirements:
        assert (f'<a href="#req-{req.id}">{req.id}</a></td><td><span class="badge no-evidence">'
                in html)


def test_report_command(tmp_path: Path, rendered, run_cli) -> None:
    _, results, evidence = rendered
    (tmp_path / "results.json").write_text(json.dumps(results), encoding="utf-8")
    write_evidence(tmp_path / "evidence.json", CampaignEvidence((evidence,), "", ""))
    got = run_cli("report", "--evidence", str(tmp_path), "--out", str(tmp_path / "out.html"))
    assert got.code == 0 and "wrote" in got.out
    assert (tmp_path / "out.html").read_text(encoding="utf-8").count('class="req"') == 18
    bad = run_cli("report", "--evidence", str(tmp_path / "none"), "--out", str(tmp_path / "x"))
    assert bad.code == 2 and "neither results.json nor evidence.json" in bad.err
    assert not (tmp_path / "x").exists()


def test_check_commands(run_cli, tmp_path: Path) -> None:
    ok = run_cli("ffa", "check", str(default_ffa_path()))
    assert ok.code == 0 and "trace: OK" in ok.out
    ok = run_cli("requirements", "check", str(default_requirements_path()))
    assert ok.code == 0 and "18 requirements" in ok.out
    bad = tmp_path / "ffa.yaml"
    bad.write_text("system: x\nhazards: []\nfunctions: []\n", encoding="utf-8")
    got = run_cli("ffa", "check", str(bad))
    assert got.code == 2 and f"{bad}:2: field 'hazards'" in got.err


def test_training_and_fault_sections_draw(tmp_path: Path) -> None:
    from assure.report.html_report import build_context

    log = [{"steps": 1000 * i, "lesson": i // 3, "mean_reward": 0.1 * i, "std_reward": 0.05,
            "mean_length": 50 - i, "success_rate": 0.1 * i} for i in range(9)]
    faults = [{"navigator": "heuristic", "suite": "fault-8-6", "shield": s, "fault": f,
               "episodes": 100, "collisions": c, "success_rate_solvable": 0.9}
              for s in ("off", "mask") for f, c in (("none", 0), ("wind=0.1", 7))]
    results = {"training": [{"policy": "policies/x", "manifest": {"algo": "ppo"}, "log": log}],
               "faults": faults}
    reqs = load_requirements(default_requirements_path())
    ctx = build_context(results, None, load_ffa(default_ffa_path()), reqs)
    assert ctx["training"][0]["svg"].startswith("<svg") and ctx["faults"]["figures"]
    assert ctx["training"][0]["svg"].count("training steps") == 3  # reward, length, success
    old_names = [{"steps": r["steps"], "reward_mean": r["mean_reward"]} for r in log]
    from assure.report.plots import training_curves

    assert training_curves("p", old_names).count("training steps") == 1
    from assure.report.fault_view import panel_sets

    (panel,) = panel_sets(results)
    curve = panel.curves["wind"]["mask"]
    assert [(p.level, p.collisions.value, p.success) for p in curve] == [
        (0.0, 0.0, 0.9), (0.1, 0.07, 0.9)]


def test_real_distinctness_report_renders(tmp_path: Path) -> None:
    from assure.distinct import check_distinct
    from assure.distinct.report import DistinctThresholds

    train = sample_layouts((8, 8), 6, 40, seed=5).layouts()
    test = train[:2] + sample_layouts((8, 8), 6, 10, seed=6).layouts()
    report = check_distinct(train, test, DistinctThresholds()).to_dict()
    results = {"distinctness": {"policies/x/training_set.json": report}}
    reqs = load_requirements(default_requirements_path())
    evidence = check_requirements(reqs, results)
    assert evidence.get("REQ-005").verdict == "fails"  # two test layouts are training layouts
    html = render_report(results, evidence, load_ffa(default_ffa_path()), reqs,
                         tmp_path / "r.html").read_text(encoding="utf-8")
    body = html.split('<section id="distinctness">')[1].split("</section>")[0]
    assert "policies/x/training_set.json" in body and "badge fails" in body
    assert "<h4>kinds" in body and "exact" in body


def test_ffa_check_reports_trace_defects(run_cli, tmp_path: Path) -> None:
    text = default_ffa_path().read_text(encoding="utf-8")
    broken = tmp_path / "ffa.yaml"
    broken.write_text(text.replace("requirements: [REQ-014]", "requirements: []"),
                      encoding="utf-8")
    got = run_cli("ffa", "check", str(broken))
    assert got.code == 1
    assert "defect: one-way trace link: requirement REQ-014 cites FFA row FFA-RA-1" in got.out


def test_rendering_is_reproducible(rendered) -> None:
    from assure.report import build_context, render_html

    _, results, evidence = rendered
    reqs = load_requirements(default_requirements_path())
    ffa = load_ffa(default_ffa_path())

    def html() -> str:
        ctx = build_context(results, evidence, ffa, reqs)
        ctx["generated"] = "fixed"
        return render_html(ctx)

    assert html() == html()


def test_report_reads_results_through_the_one_reader(tmp_path: Path, rendered, run_cli) -> None:
    """An older results.json (no format marker) is refused as the gate refuses it."""
    _, results, _ = rendered
    older = {k: v for k, v in results.items() if k != "format"}
    (tmp_path / "results.json").write_text(json.dumps(older), encoding="utf-8")
    got = run_cli("report", "--evidence", str(tmp_path), "--out", str(tmp_path / "out.html"))
    assert got.code == 2 and "no format marker" in got.err and "re-run the campaign" in got.err
    assert not (tmp_path / "out.html").exists()
