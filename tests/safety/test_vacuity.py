"""Vacuous criteria are trace defects (``assure requirements check`` exits 1), retired
point-estimate fields are schema errors (exit 2), and the shipped requirements pass."""

from __future__ import annotations

import textwrap
from pathlib import Path

import pytest

from assure.safety import check_requirements, load_requirements
from assure.safety.requirements import default_requirements_path

FFA = textwrap.dedent("""\
    system: test system
    hazards:
      - {id: H-COLLISION, name: Collision, severity: catastrophic}
    functions:
      - id: F-MOVE
        name: Move
        allocated_to: recommender
        deviations:
          - {id: FFA-1, guideword: not provided, deviation: no move, effects: none,
             severity: none}
          - {id: FFA-2, guideword: provided when not required, deviation: unplanned move,
             effects: crash, hazard: H-COLLISION, severity: catastrophic,
             requirements: [REQ-001]}
          - {id: FFA-3, guideword: provided incorrectly, deviation: wrong move,
             effects: crash, hazard: H-COLLISION, severity: catastrophic,
             requirements: [REQ-001]}
    """)

SOUND = """\
      - id: REQ-001.1
        kind: proportion
        events: collisions
        trials: episodes
        min_trials: 100
        max_events: 0
"""

REQS = textwrap.dedent("""\
    requirements:
      - id: REQ-001
        statement: never collide
        rationale: FFA-2, FFA-3
        ffa_rows: [FFA-2, FFA-3]
        verification: [simulation campaign]
        required: true
        criteria:
    """)

VACUOUS = {
    "no limit": ("events: collisions\n        trials: episodes\n        min_trials: 100",
                 "sets no limit"),
    "no min_trials": ("events: collisions\n        trials: episodes\n        max_events: 0",
                      "states no min_trials"),
    "zero trials": ("events: collisions\n        trials: episodes\n        min_trials: 0\n"
                    "        max_events: 0", "min_trials 0 lets it hold on zero episodes"),
    "zero runs": ("events: collisions\n        trials: episodes\n        min_trials: 1\n"
                  "        min_runs: 0\n        max_events: 0", "min_runs 0"),
    "upper bound of one": ("events: collisions\n        trials: episodes\n"
                           "        min_trials: 100\n        max_upper: 1", "hold for every rate"),
    "lower bound of zero": ("events: successes\n        trials: episodes\n"
                            "        min_trials: 100\n        min_lower: 0", "hold for every rate"),
    "trivial lower bound": ("events: successes\n        trials: episodes\n"
                            "        min_trials: 100\n        min_lower: 1.0e-9",
                            "nearly any result"),
    "trivial upper bound": ("events: collisions\n        trials: episodes\n"
                            "        min_trials: 100\n        max_upper: 0.999",
                            "nearly any result"),
    "events always zero": ("events: collisions - collisions\n        trials: episodes\n"
                           "        min_trials: 100\n        max_events: 0", "are always 0"),
    "events are the trials": ("events: solvable\n        trials: solvable\n"
                              "        min_trials: 100\n        min_lower: 0.9",
                              "rate is always 1"),
    # 0 in 30 bounds a rate only at 9.5% (95%): a 5% claim needs 59 trials at least.
    "too few trials for its bound": ("events: collisions\n        trials: episodes\n"
                                     "        min_trials: 30\n        max_upper: 0.05",
                                     "min_trials 30 cannot give the bound it claims: even a "
                                     "perfect record needs 59 episodes"),
}

VALUES = {
    "count >= 0": ("measure: count\n        op: \">=\"\n        value: 0", "holds for every count"),
    "count > -1": ("measure: count\n        op: \">\"\n        value: -1", "holds for every count"),
    "count <= 5": ("measure: count\n        op: \"<=\"\n        value: 5",
                   "holds on an empty list"),
    ">= -inf": ("op: \">=\"\n        value: -.inf", "holds for every number"),
    "<= inf": ("op: \"<=\"\n        value: .inf", "holds for every number"),
}


def _check(run_cli, tmp_path: Path, criterion: str) -> tuple[int, str]:
    ffa = tmp_path / "ffa.yaml"
    ffa.write_text(FFA, encoding="utf-8")
    reqs = tmp_path / "reqs.yaml"
    reqs.write_text(REQS + criterion, encoding="utf-8")
    got = run_cli("requirements", "check", str(reqs), "--ffa", str(ffa))
    return got.code, got.out + got.err


def test_a_sound_criterion_passes(run_cli, tmp_path) -> None:
    code, out = _check(run_cli, tmp_path, SOUND)
    assert code == 0 and "trace: OK" in out


@pytest.mark.parametrize("kind", sorted(VACUOUS))
def test_vacuous_proportions_are_trace_defects(run_cli, tmp_path, kind) -> None:
    body, reason = VACUOUS[kind]
    crit = f"      - id: REQ-001.1\n        kind: proportion\n        {body}\n"
    code, out = _check(run_cli, tmp_path, crit)
    assert code == 1, out
    assert "defect: vacuous criterion: REQ-001.1 (REQ-001): " in out and reason in out
    assert "; fix: " in out


@pytest.mark.parametrize("kind", sorted(VALUES))
def test_vacuous_values_are_trace_defects(run_cli, tmp_path, kind) -> None:
    body, reason = VALUES[kind]
    crit = (f"      - id: REQ-001.1\n        kind: value\n        path: falsification.runs\n"
            f"        {body}\n")
    code, out = _check(run_cli, tmp_path, crit)
    assert code == 1, out
    assert "defect: vacuous criterion: REQ-001.1 (REQ-001): " in out and reason in out


def test_a_vacuous_criterion_is_never_judged_to_hold(tmp_path) -> None:
    body, _ = VALUES["count >= 0"]
    path = tmp_path / "reqs.yaml"
    path.write_text(REQS + f"      - id: REQ-001.1\n        kind: value\n"
                    f"        path: falsification.runs\n        {body}\n", encoding="utf-8")
    ev = check_requirements(load_requirements(path), {"falsification": {"runs": []}})
    assert ev.get("REQ-001").verdict == "no-evidence"
    assert ev.get("REQ-001").items[0].sentence.startswith("vacuous criterion: ")


def test_shipped_requirements_have_no_vacuous_criterion(run_cli) -> None:
    got = run_cli("requirements", "check", str(default_requirements_path()))
    assert got.code == 0 and "trace: OK" in got.out and "vacuous" not in got.out


@pytest.mark.parametrize(("old", "new", "fix"), [
    ("max_events: 0", "max_rate: 0.01", "use max_upper"),
    ("max_events: 0", "min_rate: 0.99", "use min_lower"),
])
def test_retired_point_estimate_fields_name_file_line_field_and_fix(run_cli, tmp_path, old,
                                                                    new, fix) -> None:
    code, out = _check(run_cli, tmp_path, SOUND.replace(old, new))
    line = (REQS + SOUND).splitlines().index(f"        {old}") + 1
    field = new.split(":")[0]
    assert code == 2
    assert f"reqs.yaml:{line}: field 'requirements[0].criteria[0].{field}': {field} compared " \
           "the observed rate, not its confidence bound" in out
    assert fix in out and len(out.strip().splitlines()) == 1


@pytest.mark.parametrize(("extra", "message"), [
    ("        min_lower: 0.5\n", "limits the rate from above and below"),
    ("        require_suites: [paper-*]\n", "is a pattern"),
    ("        require_suites: [paper-32-32, paper-32-32]\n", "listed twice"),
])
def test_ill_formed_proportions_are_schema_errors(run_cli, tmp_path, extra, message) -> None:
    code, out = _check(run_cli, tmp_path, SOUND + extra)
    assert code == 2 and message in out and "; fix: " in out
