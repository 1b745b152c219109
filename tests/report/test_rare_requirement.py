"""The report shows a ``rare`` criterion's verdict (REQ-018) through the requirements table,
with its figures and the method named."""

from __future__ import annotations

import html
import sys
from pathlib import Path

from assure.rare.estimate import METHOD
from assure.report import render_report
from assure.results import RESULTS_FORMAT
from assure.safety import (
    check_requirements,
    default_ffa_path,
    default_requirements_path,
    load_ffa,
    load_requirements,
)

sys.path.insert(0, str(Path(__file__).parent.parent / "safety"))
from test_rare_criterion import CANDIDATE, estimate  # noqa: E402


def test_the_report_shows_the_rare_requirement_with_its_method(tmp_path: Path) -> None:
    reqs = load_requirements(default_requirements_path())
    results = {"format": RESULTS_FORMAT, "candidate": CANDIDATE,
               "rare_events": {"method": METHOD, "estimates": [estimate()]},
               "inputs": {"scenarios/campaign.yaml": "0" * 64}}
    evidence = check_requirements(reqs, results, created="2026-01-01T00:00:00+00:00")
    assert evidence.get("REQ-018").verdict == "holds"
    out = render_report(results, evidence, load_ffa(default_ffa_path()), reqs,
                        tmp_path / "r.html")
    text = html.unescape(out.read_text(encoding="utf-8"))
    # The item's sentence (the rare-event section names the method as "Method: ...").
    assert "REQ-018.1" in text and f"method: {METHOD}" in text
    assert "one-sided 95% upper bound 1.77e-3" in text
