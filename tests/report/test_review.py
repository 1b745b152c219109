"""What a reviewer is handed: the release diff, summary.md, the GSN export, portable outputs,
the reading path through the report, and progress a CI log shows as it happens."""

from __future__ import annotations

import io
import re
import shutil
from pathlib import Path

import yaml

import assure
from assure.commands.campaign import ProgressLines
from assure.gate import run_gate
from assure.gate.release_diff import release_diff
from assure.report.safety_view import anchor
from assure.safety import load_evidence, load_requirements
from assure.safety.gsn import gsn_key

from .conftest import run_from

PHASES = ("suites", "evaluate", "coverage", "distinctness", "falsification", "equivalence",
          "safety case")
OUTPUTS = ("report.html", "evidence.json", "summary.md", "junit.xml", "results.json",
           "argument.gsn.yaml")


def test_ci_log_shows_each_phase_start_and_end_with_elapsed_time(reviewed):
    assert reviewed.code == 0 and not reviewed.stderr, reviewed.stderr
    lines = reviewed.stdout.splitlines()
    for phase in PHASES:
        assert any(re.fullmatch(rf"\[ *\d+:\d\d\] {phase}: start.*", x) for x in lines), phase
        assert any(re.fullmatch(rf"\[ *\d+:\d\d\] {phase}: done.*", x) for x in lines), phase
    assert lines.index(next(x for x in lines if "evaluate: start" in x)) < lines.index(
        next(x for x in lines if "evaluate: done" in x))


def test_a_line_every_tenth_of_the_work_units():
    out = io.StringIO()
    lines = ProgressLines(out)
    for done in range(0, 201):
        lines("evaluate", done, 200)
    said = out.getvalue().splitlines()
    assert [x.split("] ", 1)[1] for x in said] == (
        ["evaluate: start (200 work units)"]
        + [f"evaluate: {p}% ({p * 2} of 200 work units)" for p in range(10, 100, 10)]
        + ["evaluate: done, 200 work units"])


def test_the_diff_is_the_gates_own_comparison(reviewed, released, tmp_path):
    from assure.gate.release import release

    policy = reviewed.root / "policy.yaml"
    target = release("policies/tiny", released.out, tmp_path / "releases", root=released.root,
                     first_release=True, policy_file=released.root / "policy.yaml")
    diff = release_diff(reviewed.out, target, reviewed.root, policy=policy)
    of_evidence = release_diff(reviewed.out, released.out, reviewed.root,
                               policy=policy)  # no gate: no release
    assert [c.runs for c in of_evidence.candidates] == [c.runs for c in diff.candidates]
    gate = run_gate(reviewed.out, baseline_dir=target, root=reviewed.root, policy=policy)
    (cand,) = diff.candidates
    assert cand.gate == "fail" and not gate.passed
    shown = {r.key: r.comparison for r in cand.runs if r.comparison is not None}
    assert shown == {c.key: c for c in gate.baseline.comparisons}
    assert cand.regressions == gate.baseline.unmatched + [
        r.sentence() for r in gate.baseline.regressions] + gate.baseline.missing_layout_runs
    # The reviewed candidate flew at a 6-step limit: the gate refuses to compare it with the
    # 120-step release at all (issue 25), and the diff shows that refusal, not a bound.
    assert not shown and any("max_steps 6 vs 120" in r for r in cand.regressions)
    assert ("REQ-G2", "holds", "fails") in cand.requirements
    assert any(name == "campaign.yaml" for name, _, _ in diff.inputs_changed)


def test_the_report_opens_with_the_diff(reviewed):
    html = (reviewed.out / "report.html").read_text()
    assert 0 < html.index('<section id="diff">') < html.index('<section id="verdict">')
    diff = html[html.index('<section id="diff">'):html.index('<section id="verdict">')]
    assert "other conditions" in diff and "REQ-G2" in diff
    assert "paper-12-10 / mask+rta / none" in diff and "Inputs that changed" in diff


def test_without_a_baseline_there_is_no_diff(released):
    assert 'id="diff"' not in (released.out / "report.html").read_text()


def test_summary_md_is_short_link_free_and_names_the_regressions(reviewed):
    text = (reviewed.out / "summary.md").read_text()
    assert "](" not in text and "<a" not in text and "http" not in text
    assert "| `policies/tiny@mask+rta` | **fails** | 1 | 1 | 0 |" in text
    assert re.search(r"^- \*\*REQ-G2\*\* fails for `policies/tiny@mask\+rta`: .+$", text, re.M)
    assert re.search(r"^\| `policies/tiny@mask\+rta` \| paper-12-10 / mask\+rta / none \|.*"
                     r"not compared \(refused, listed below", text, re.M)
    assert len(text.splitlines()) < 40


def test_the_gsn_export_parses_back_with_every_requirement_and_item(reviewed):
    doc = yaml.safe_load((reviewed.out / "argument.gsn.yaml").read_text())
    module = doc.pop("module")
    assert "policies/tiny@mask+rta" in module["brief"]
    for key, element in doc.items():
        assert re.fullmatch(r"(G|S|Sn|C)[-\w]*", key) and element["text"], key
        for target in element.get("supportedBy", []) + element.get("inContextOf", []):
            assert target in doc, (key, target)
        if key.startswith("G") or (key.startswith("S") and not key.startswith("Sn")):
            assert element.get("undeveloped", False) == ("supportedBy" not in element), key
    case = load_evidence(reviewed.out / "evidence.json").primary
    reqs = load_requirements(reviewed.root / "requirements.yaml")
    for req in reqs.requirements:
        assert gsn_key(f"gsn:G-{req.id}", "goal") in doc
    solutions = " ".join(e["text"] for k, e in doc.items() if k.startswith("Sn-"))
    items = [i.id for r in case.requirements for i in r.items]
    assert items and all(i in solutions for i in items)
    assert any(k.startswith("C-") and e["text"].startswith("Assumption: ")
               for k, e in doc.items())


def test_no_output_names_the_folder_it_was_made_in(reviewed, released):
    for campaign in (reviewed, released):
        here = {str(campaign.root), str(campaign.root.resolve()),
                str(campaign.root.parent), str(campaign.root.resolve().parent)}
        for name in OUTPUTS:
            text = (campaign.out / name).read_text()
            leaks = [h for h in here if h in text]
            assert not leaks, (name, leaks)
    cards = (reviewed.out / "report.html").read_text()
    assert "navigator=policies/tiny" in cards


def test_the_shipped_requirements_are_named_without_the_install_path(tmp_path):
    # The small fixture campaign judges on the FFA and requirements shipped in the package.
    root = tmp_path / "small"
    shutil.copytree(Path(__file__).parents[1] / "campaign" / "fixtures" / "small", root,
                    ignore=shutil.ignore_patterns("expected", "out"))
    campaign = run_from(root)
    assert campaign.code == 0, campaign.stderr
    package = str(Path(assure.__file__).resolve().parent)
    for name in OUTPUTS:
        text = (campaign.out / name).read_text()
        assert str(tmp_path) not in text and package not in text, name
    assert '"<assure>/data/requirements.yaml"' in (campaign.out / "results.json").read_text()


def test_the_reading_path_links_requirements_and_items_both_ways(reviewed):
    html = (reviewed.out / "report.html").read_text()
    verdict = html[html.index('<section id="verdict">'):html.index('<section id="paper-tables">')]
    case = load_evidence(reviewed.out / "evidence.json").primary
    for req in case.requirements:
        for item in req.items:
            assert f'href="#item-{anchor(item.id)}"' in verdict, item.id
            block = html[html.index(f'id="item-{anchor(item.id)}"'):]
            block = block[:block.index("</div>")]
            assert f'href="#verdict-{anchor(req.id)}"' in block
            assert f'<tr id="verdict-{anchor(req.id)}">' in verdict
            assert "Reproduce: <code>assure run-campaign" in block
            assert "assure gate --evidence DIR --candidate policies/tiny@mask+rta" in block
    assert ("The case claims that policy policies/tiny deployed behind the mask+rta shield is "
            "acceptably safe") in verdict
    assert "under assumptions A-" in verdict and "REQ-G2 fails" in verdict


def test_a_baseline_that_is_not_evidence_is_refused_before_any_work(run_cli, tmp_path):
    got = run_cli("run-campaign", "--config", str(tmp_path / "c.yaml"), "--out",
                  str(tmp_path / "out"), "--baseline", str(tmp_path))
    assert got.code == 2 and "--baseline" in got.err and "no evidence.json" in got.err
    assert not (tmp_path / "out").exists()


def test_report_command_takes_a_baseline_and_writes_beside_its_output(
        reviewed, released, run_cli, tmp_path: Path):
    out = tmp_path / "review" / "report.html"
    out.parent.mkdir()
    got = run_cli("report", "--evidence", str(reviewed.out), "--baseline", str(released.out),
                  "--out", str(out), "--root", str(reviewed.root))
    assert got.code == 0, got.err
    assert '<section id="diff">' in out.read_text()
    assert (out.parent / "summary.md").is_file() and (out.parent / "argument.gsn.yaml").is_file()
    bad = run_cli("report", "--evidence", str(reviewed.out), "--baseline", str(tmp_path),
                  "--out", str(out), "--force")  # summary.md is there now: --force
    assert bad.code == 2 and "--baseline" in bad.err
