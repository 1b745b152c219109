"""The report's fault curves: a panel set per navigator and configuration, exact intervals,
the path-length cost, and a figure that draws all three."""

from __future__ import annotations

import math

from assure.report.fault_plots import faults_section
from assure.report.fault_view import mean_success_steps, panel_sets
from assure.safety.stats import interval


def _run(config: str, shield: str, fault: str, collisions: int, nav: str = "policies/p") -> dict:
    size, k = (config.split("/") + [None])[:2]
    outcomes = ["collision"] * collisions + ["success"] * (20 - collisions)
    lengths = [5] * collisions + [10 + i % 3 for i in range(20 - collisions)]
    return {"kind": "fault", "navigator": nav, "shield": shield, "fault": fault,
            "suite": f"fault-{config.replace('/', '-')}", "configuration": config,
            "size": int(size) if k else None, "n_obstacles": int(k) if k else None,
            "episodes": 20, "collisions": collisions, "successes": 20 - collisions,
            "solvable": 20, "success_rate_solvable": (20 - collisions) / 20,
            "outcomes": outcomes, "lengths": lengths}


def _results() -> dict:
    runs = [_run(c, s, f, n) for c in ("32/128", "32/256", "edge-cases")
            for s in ("off", "mask+rta") for f, n in (("none", 0), ("wind=0.05", 3),
                                                       ("wind=0.1", 6))]
    return {"faults": runs + [_run("32/128", "off", "wind=0.1", 9, nav="heuristic")]}


def test_one_panel_set_per_navigator_and_configuration() -> None:
    sets = panel_sets(_results())
    assert [(s.navigator, s.configuration) for s in sets] == [
        ("policies/p", "32/128"), ("policies/p", "32/256"), ("policies/p", "edge-cases"),
        ("heuristic", "32/128")]
    curve = sets[1].curves["wind"]["mask+rta"]
    assert [p.level for p in curve] == [0.0, 0.05, 0.1]
    assert [p.collisions.k for p in curve] == [0, 3, 6]  # its own configuration's runs
    # No fault-free run of the heuristic here: its curve has no made-up origin.
    assert [p.level for p in sets[3].curves["wind"]["off"]] == [0.1]


def test_points_carry_exact_intervals_and_the_path_cost() -> None:
    p = panel_sets(_results())[0].curves["wind"]["off"][2]
    assert p.collisions.bounds == interval(6, 20)
    assert p.success_bounds == interval(14, 20)
    assert math.isclose(p.mean_steps, mean_success_steps(_run("32/128", "off", "wind=0.1", 6)))
    assert 10 <= p.mean_steps <= 12  # collisions (5 steps) are not in the cost


def test_the_section_draws_a_figure_per_panel_set_and_a_row_per_run() -> None:
    section = faults_section(_results())
    assert len(section["figures"]) == 4 and len(section["rows"]) == 19
    first = section["figures"][0]
    assert first["title"] == "p on 32/128 random layouts (20 episodes a point)"
    for label in ("collision rate (95% CP)", "success over solvable (95% CP)",
                  "steps per successful episode"):
        assert label in first["svg"]
    row = section["rows"][4]
    assert row[:4] == ["p", "32/128", "mask+rta", "wind=0.05"] and "–" in row[6]


def test_drawn_aside_or_here_the_section_is_the_same_bytes(monkeypatch) -> None:
    """The report draws the fault section in a forked child (assure.report.parallel); where
    it cannot fork it draws it in process: the same section, ids in their own space."""
    import multiprocessing

    from assure.report import parallel
    from assure.report.svg import id_state, reset_ids

    reset_ids()
    aside = parallel.Aside(faults_section, _results(), "g")
    assert aside._future is not None  # this machine forks: drawn in the child
    forked = aside.result()
    before = id_state()
    monkeypatch.setattr(multiprocessing, "get_all_start_methods", lambda: ["spawn"])
    here = parallel.Aside(faults_section, _results(), "g")
    assert here._future is None
    assert here.result() == forked
    assert id_state() == before  # the caller's figure numbering goes on where it was
    assert 'id="g0-' in forked["figures"][0]["svg"]
    assert 'id="f' not in "".join(f["svg"] for f in forked["figures"])
