"""The ``rare`` criterion: a rare-event estimate's one-sided upper bound against a limit.

Each test feeds the case that must refuse: a bound over the limit, an estimate over it, a
refused (degenerate) estimate, too few episodes, a forged bound, no section, no match, and
criterion fields that are not valid.
"""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest
from scipy.stats import norm

from assure.errors import InputError
from assure.rare.estimate import METHOD
from assure.safety import default_ffa_path, default_requirements_path, load_ffa
from assure.safety.requirements import load_requirements
from assure.safety.trace import build_trace_graph, trace_defects
from assure.safety.verdicts import check_requirements

CANDIDATE = {"name": "policies/ppo-lstm-16@mask+rta", "policy": "policies/ppo-lstm-16",
             "shield": "mask+rta"}


def estimate(p: float = 1.51e-3, se: float = 1.6e-4, **over) -> dict:
    """A rare_events record like the shipped default's candidate estimate."""
    est = {"entry": 0, "navigator": "policies/ppo-lstm-16", "candidate": CANDIDATE["name"],
           "shield": "mask+rta", "risk": "", "size": 16, "n_obstacles": 24,
           "fault": "sensor-miss=0.001", "seed": 0, "max_steps": 1000, "budget": 2000,
           "min_ess": 30.0, "command": "assure estimate ...", "event": "collision",
           "estimate": p, "std_error": se, "confidence": 0.95,
           "interval": [max(0.0, p - 1.96 * se), p + 1.96 * se],
           "upper": p + float(norm.ppf(0.95)) * se, "ess": 80.9, "weight_mean": 0.97,
           "failures": 287, "episodes": 1600, "adapt_episodes": 400,
           "nominal": {"sensor-miss": 0.001}, "proposal": {"components": []},
           "degenerate": None, "mc_episodes_per_episode": 35.2, "stages": []}
    return {**est, **over}


def refused(**over) -> dict:
    return estimate(**{
        "interval": None, "upper": None, "ess": 6.3, "failures": 12,
        "degenerate": "weights degenerate: 12 failures carry an effective sample size of "
                      "6.3 < 30, a few weights dominate the mean; raise --episodes", **over})


def results(*estimates: dict, candidate: dict | None = CANDIDATE) -> dict:
    return {"candidate": candidate, "rare_events": {"method": METHOD,
                                                    "estimates": list(estimates)}}


@pytest.fixture(scope="module")
def reqs():
    return load_requirements(default_requirements_path())


def req018(reqs, res: dict):
    return check_requirements(reqs, res).get("REQ-018")


def test_the_shipped_default_estimate_holds_and_names_the_method(reqs) -> None:
    verdict = req018(reqs, results(estimate()))
    assert verdict.verdict == "holds" and not verdict.required
    (item,) = verdict.items
    assert item.kind == "rare" and item.bound == pytest.approx(1.773e-3, rel=1e-3)
    assert item.threshold == 3e-3 and item.measured == 1.51e-3
    assert METHOD in item.sentence and "1.51e-3" in item.sentence
    assert "upper bound 1.77e-3" in item.sentence and item.details["command"]


def test_a_bound_over_the_limit_is_not_shown(reqs) -> None:
    # The estimate is under 3e-3, its bound over it: not shown, never holds.
    verdict = req018(reqs, results(estimate(p=2.5e-3, se=5e-4)))
    assert verdict.verdict == "no-evidence"
    assert "over the limit 3.00e-3: not shown" in verdict.items[0].sentence


def test_an_estimate_over_the_limit_fails(reqs) -> None:
    # The uniform control behind mask+rta at the same setting: 5.83e-3, bound 6.61e-3.
    verdict = req018(reqs, results(estimate(p=5.83e-3, se=4.7e-4)))
    assert verdict.verdict == "fails"
    assert "estimate itself is over the limit" in verdict.items[0].sentence


def test_a_refused_estimate_is_not_evidence(reqs) -> None:
    verdict = req018(reqs, results(refused()))
    assert verdict.verdict == "no-evidence"
    assert "refused a bound: weights degenerate" in verdict.items[0].sentence
    no_failure = refused(estimate=0.0, std_error=0.0, ess=0.0, failures=0,
                         degenerate="no failure in 1600 estimation episodes: the proposal "
                                    "never reached the event; raise --episodes")
    assert req018(reqs, results(no_failure)).verdict == "no-evidence"


@pytest.mark.parametrize(("over", "why"), [
    ({"episodes": 160, "adapt_episodes": 40, "budget": 200}, "only 160 estimation episodes"),
    ({"ess": 12.0}, "effective sample size of 12.0, 30 needed"),
    ({"upper": 1.0e-3}, "the record is inconsistent"),
    ({"std_error": None}, "no standard error"),
])
def test_too_little_or_inconsistent_evidence_is_no_evidence(reqs, over, why) -> None:
    # A campaign config's min_ess of 1 lets ESS 12 through; the criterion does not. A
    # std_error of None with a bound cannot come from the estimator.
    verdict = req018(reqs, results(estimate(**over)))
    assert verdict.verdict == "no-evidence" and why in verdict.items[0].sentence


def test_missing_section_or_no_matching_estimate_is_no_evidence(reqs) -> None:
    assert req018(reqs, {"candidate": CANDIDATE}).verdict == "no-evidence"
    assert req018(reqs, {"candidate": CANDIDATE, "rare_events": None}).verdict == "no-evidence"
    assert req018(reqs, results()).verdict == "no-evidence"
    for over in ({"fault": "sensor-miss=0.0001"}, {"shield": "mask"}, {"size": 12},
                 {"n_obstacles": 16}, {"event": "timeout"}, {"max_steps": 300},
                 {"candidate": None}, {"candidate": "policies/other@mask+rta"}):
        verdict = req018(reqs, results(estimate(**over)))
        assert verdict.verdict == "no-evidence", over
        assert "no rare-event estimate matches" in verdict.items[0].sentence, over


def test_without_a_candidate_nothing_stands_in_for_it(reqs) -> None:
    verdict = req018(reqs, results(estimate(), candidate=None))
    assert verdict.verdict == "no-evidence"
    assert "no candidate to judge" in verdict.items[0].sentence
    # A null-policy control's case (assure.safety.controls) names the control: no estimate.
    control = {"name": "north@mask+rta", "policy": "north", "shield": "mask+rta"}
    assert req018(reqs, results(estimate(), candidate=control)).verdict == "no-evidence"


def test_a_malformed_section_is_no_evidence_with_the_reason(reqs) -> None:
    bad = estimate(degenerate="weights degenerate")  # a bound and a refusal at once
    verdict = req018(reqs, results(bad))
    assert verdict.verdict == "no-evidence"
    assert "not readable" in verdict.items[0].sentence


RARE = textwrap.dedent("""\
    requirements:
      - id: REQ-001
        statement: rare collisions
        rationale: FFA-1
        ffa_rows: [FFA-1]
        verification: [simulation campaign]
        required: false
        criteria:
          - id: REQ-001.1
            kind: rare
            select: {navigator: [candidate], shield: [deployed], fault: ["sensor-miss=*"]}
            max_upper: 0.01
            min_episodes: 100
    """)


def _load(tmp_path: Path, text: str):
    path = tmp_path / "reqs.yaml"
    path.write_text(text, encoding="utf-8")
    return load_requirements(path)


def test_several_estimates_are_claimed_together(tmp_path: Path) -> None:
    reqs = _load(tmp_path, RARE)
    two = results(estimate(), estimate(entry=1, fault="sensor-miss=0.002", p=3e-3, se=3e-4))
    items = check_requirements(reqs, two).get("REQ-001").items
    assert [i.verdict for i in items] == ["holds", "holds"]
    z = float(norm.ppf(1 - 0.05 / 2))
    assert items[0].bound == pytest.approx(1.51e-3 + z * 1.6e-4)
    assert "family-wise over 2 estimates" in items[0].sentence


@pytest.mark.parametrize(("old", "new", "field"), [
    ("max_upper: 0.01", "max_upper: 0", "max_upper"),
    ("max_upper: 0.01", "max_upper: 1.5", "max_upper"),
    ("max_upper: 0.01", "max_upper: .nan", "max_upper"),
    ("min_episodes: 100", "min_episodes: 0", "min_episodes"),
    ("min_episodes: 100", "", "min_episodes"),
    ("max_upper: 0.01", "", "max_upper"),
    ("min_episodes: 100", "min_episodes: 100\n        min_ess: 0", "min_ess"),
    ("min_episodes: 100", "min_episodes: 100\n        confidence: 1", "confidence"),
    ("min_episodes: 100", "min_episodes: 100\n        max_events: 0", "max_events"),
    ('fault: ["sensor-miss=*"]', 'fault: ["sensor-miss=*"], event: [crash]', "event"),
    ('fault: ["sensor-miss=*"]', 'fault: ["sensor-miss=*"], suite: [x]', "suite"),
    ("shield: [deployed]", "shield: [mask+nothing]", "shield"),
    ("shield: [deployed]", "shield: []", "shield"),
    ("navigator: [candidate]", "navigator: []", "navigator"),
])
def test_bad_criterion_fields_are_refused_naming_the_field(tmp_path: Path, old, new,
                                                            field) -> None:
    text = RARE.replace(old, new)
    assert text != RARE
    with pytest.raises(InputError) as err:
        _load(tmp_path, text)
    message = str(err.value)
    assert "reqs.yaml:" in message and field in message and "fix:" in message
    assert "\n" not in message


def test_a_trivial_limit_is_a_vacuous_criterion(tmp_path: Path) -> None:
    reqs = _load(tmp_path, RARE.replace("max_upper: 0.01", "max_upper: 0.995"))
    (item,) = check_requirements(reqs, results(estimate())).get("REQ-001").items
    assert item.verdict == "no-evidence" and "vacuous criterion" in item.sentence


def test_the_shipped_requirement_is_traced_without_defect(reqs) -> None:
    ffa = load_ffa(default_ffa_path())
    graph = build_trace_graph(ffa, reqs)
    assert trace_defects(graph) == []
    assert "requirement:REQ-018" in graph.successors("row:FFA-SO-1")
    assert "REQ-018" in next(d for f in ffa.functions for d in f.deviations
                             if d.id == "FFA-SO-1").requirements


def test_the_default_campaign_makes_the_estimate_req018_needs(reqs) -> None:
    # REQ-018 is about the shipped default's first estimate: a change to that entry (another
    # rate, layouts or a smaller budget) must come with the requirement's.
    from assure.campaign.config import load_campaign
    from assure.rare.estimate import RareOptions

    cfg = load_campaign(Path(__file__).parents[2] / "scenarios" / "campaign.yaml")
    (crit,) = reqs.get("REQ-018").criteria
    entry = next(e for e in cfg.rare_events if e.for_candidates)
    sel = crit.select
    assert entry.shield is None and sel.navigator == ["candidate"] and sel.shield == ["deployed"]
    assert [entry.size, entry.obstacles, entry.fault, entry.event] == [
        *sel.size, *sel.obstacles, *sel.fault, *sel.event]
    pilot = int(entry.episodes * RareOptions(entry.episodes).adapt_fraction)
    assert entry.episodes - pilot >= crit.min_episodes
    assert entry.min_ess >= crit.min_ess and cfg.max_steps == reqs.conditions.max_steps


def test_requirements_check_refuses_a_bad_rare_criterion_in_one_line(run_cli,
                                                                     tmp_path: Path) -> None:
    text = default_requirements_path().read_text(encoding="utf-8")
    marker = "        max_upper: 3.0e-3\n        min_episodes: 1600\n"
    assert marker in text
    path = tmp_path / "r.yaml"
    path.write_text(text.replace(marker, "        max_upper: 3.0e-3\n"), encoding="utf-8")
    got = run_cli("requirements", "check", str(path))
    assert got.code == 2 and got.err.count("\n") == 1
    assert "r.yaml:" in got.err and "min_episodes" in got.err and "fix:" in got.err
