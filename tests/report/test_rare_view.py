"""The report's rare-event section: every estimate with its interval, one-sided bound, ESS
and episodes spent, a refusal shown as such, and the method named."""

from __future__ import annotations

from pathlib import Path

import pytest

from assure.errors import InputError
from assure.rare.estimate import METHOD
from assure.report import render_report
from assure.report.rare_view import rare_view
from assure.results import RESULTS_FORMAT
from assure.safety import default_ffa_path, default_requirements_path, load_ffa, load_requirements


def _estimate(**over: object) -> dict:
    base = {"entry": 0, "navigator": "planner", "candidate": None, "shield": "mask+memory",
            "risk": "", "size": 16, "n_obstacles": 24, "fault": "sensor-miss=0.0001",
            "seed": 0, "max_steps": 1000, "budget": 4000, "min_ess": 30.0,
            "command": "assure estimate --navigator planner --seed 0", "event": "collision",
            "estimate": 0.000109, "std_error": 8.5e-06, "confidence": 0.95,
            "interval": [9.24e-05, 0.000126], "upper": 0.000123, "ess": 154.3,
            "weight_mean": 0.99, "failures": 257, "episodes": 3200, "adapt_episodes": 800,
            "nominal": {"sensor-miss": 0.0001}, "proposal": {"components": []},
            "degenerate": None, "mc_episodes_per_episode": 463.4, "stages": []}
    return {**base, **over}


DEGENERATE = _estimate(
    entry=1, navigator="policies/p", candidate="policies/p@mask+rta", shield="mask+rta",
    estimate=0.00098, interval=None, upper=None, ess=6.3, failures=12, episodes=160,
    adapt_episodes=40, budget=200, degenerate="weights degenerate: 12 failures carry an "
    "effective sample size of 6.3 < 30, a few weights dominate the mean; raise --episodes")
NO_FAILURE = _estimate(entry=2, fault="phantom=0.05", estimate=0.0, interval=None, upper=None,
                       ess=0.0, failures=0, degenerate="no failure in 3200 estimation episodes")
SECTION = {"method": METHOD, "estimates": [_estimate(), DEGENERATE, NO_FAILURE]}


def _render(tmp_path: Path, results: dict) -> str:
    reqs = load_requirements(default_requirements_path())
    out = render_report(results, None, load_ffa(default_ffa_path()), reqs, tmp_path / "r.html")
    html = out.read_text(encoding="utf-8")
    return html.split('<section id="rare-events">')[1].split("</section>")[0]


def test_each_estimate_shows_its_interval_bound_ess_and_episodes(tmp_path: Path) -> None:
    results = {"format": RESULTS_FORMAT, "rare_events": SECTION,
               "inputs": {"scenarios/campaign.yaml": "0" * 64}}
    body = _render(tmp_path, results)
    assert f"Method: {METHOD}." in body
    ok = body.split("<tr><td>planner</td>")[1].split("</tr>")[0]
    for shown in ("0.000109", "[9.24e-05, 0.000126]", "0.000123", "154.3", "257",
                  "4000 (800 pilot + 3200)", "95%", "463", "16x16, 24 obstacles"):
        assert shown in ok, shown
    refused = body.split("<tr><td>policies/p (candidate)</td>")[1].split("</tr>")[0]
    assert "<b>refused: degenerate weights</b>" in refused and ">none<" in refused
    assert "200 (40 pilot + 160)" in refused and "6.3" in refused
    assert "refused: no failure" in body
    assert "policies/p (candidate) behind mask+rta under sensor-miss=0.0001: weights " \
           "degenerate" in body  # the reason, in full
    assert "<code>assure estimate --navigator planner --seed 0</code>" in body
    assert "assure run-campaign --config scenarios/campaign.yaml" in body


def test_without_the_section_the_report_says_no_evidence_yet(tmp_path: Path) -> None:
    assert "no evidence yet" in _render(tmp_path, {})
    assert "no evidence yet" in _render(tmp_path, {"rare_events": None})


def test_the_view_counts_refusals_and_refuses_a_malformed_section() -> None:
    view = rare_view({"rare_events": SECTION})
    assert view is not None and view["n_refused"] == 2
    assert [r["refused"] for r in view["rows"]] == [None, "degenerate weights", "no failure"]
    assert view["rows"][1]["worth"] == ""  # no gain is claimed for a refused estimate
    with pytest.raises(InputError, match="rare_events field 'ess'"):
        rare_view({"rare_events": {**SECTION, "estimates": [_estimate(ess="many")]}})
    with pytest.raises(InputError, match="lacks budget"):
        rare_view({"rare_events": {**SECTION, "estimates": [
            {k: v for k, v in _estimate().items() if k != "budget"}]}})
