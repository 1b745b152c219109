"""The training section's seed spread: every seed side by side, the ranking rule, the floor."""

from __future__ import annotations

from assure.data import paper_tables
from assure.report.seed_view import seed_spreads
from assure.report.tables import paper_comparison, seed_names

CONFIGS = paper_tables()["configurations"]
BEST = [max(v[i] for v in paper_tables()["successes"].values()) for i in range(len(CONFIGS))]


def _runs(nav: str, successes: list[int], collisions: int = 0) -> list[dict]:
    out = []
    for config, s in zip(CONFIGS, successes, strict=True):
        size, k = (int(x) for x in config.split("/"))
        out.append({"navigator": nav, "suite": f"paper-{size}-{k}", "kind": "paper",
                    "size": size, "n_obstacles": k, "shield": "off", "fault": "none",
                    "episodes": 2000, "successes": s, "collisions": collisions,
                    "mean_reward": 0.9})
    return out


def _results(shipped: list[int], others: dict[str, list[int]]) -> dict:
    runs = _runs("policies/p", shipped)
    for name, succ in others.items():
        runs += _runs(name, succ, collisions=1)
    seeds = [{"policy": n, "seed": i + 1} for i, n in enumerate(others)]
    return {"runs": runs, "training": [{"policy": "policies/p", "seed": 0, "log": [],
                                        "manifest": {}, "seeds": seeds}]}


def test_spread_per_column_and_the_shipped_seed_ranked_best() -> None:
    above = [b + 1 for b in BEST]
    results = _results(above, {"policies/seeds/p-1": BEST, "policies/seeds/p-2": above})
    (view,) = seed_spreads(results)
    assert view["configs"] == CONFIGS and view["floor"] == BEST
    assert [r["policy"] for r in view["seeds"]] == ["policies/p", "policies/seeds/p-1",
                                                   "policies/seeds/p-2"]
    mean, low, high, interval = view["rows"]
    assert low["cells"] == [f"{b:g}" for b in BEST] and high["cells"] == [f"{a:g}" for a in above]
    assert mean["collisions"] == f"{16 / 3:.1f}" and interval["label"].startswith("95%")
    assert view["shipped_is_best"] and view["min_meets_floor"]


def test_a_better_other_seed_and_a_seed_below_the_floor_are_called_out() -> None:
    below = list(BEST)
    below[3] -= 10
    results = _results(below, {"policies/seeds/p-1": [b + 5 for b in BEST]})
    (view,) = seed_spreads(results)
    assert not view["shipped_is_best"] and not view["min_meets_floor"]
    assert [r["policy"] for r in view["seeds"] if r["best"]] == ["policies/seeds/p-1"]


def test_other_seeds_stay_out_of_tables_1_and_2() -> None:
    results = _results(BEST, {"policies/seeds/p-1": BEST})
    assert seed_names(results) == {"policies/seeds/p-1"}
    labels = [r["label"] for r in paper_comparison(results)["success"]]
    assert "assure: p (off)" in labels and not any("p-1" in label for label in labels)


def test_no_other_seed_no_spread() -> None:
    results = _results(BEST, {})
    results["training"][0].pop("seeds")
    assert seed_spreads(results) == []


def _block(chosen: str = "policies/p") -> dict:
    cands = [{"policy": "policies/p", "seed": 0, "successes": BEST, "collisions": [0] * 8},
             {"policy": "policies/seeds/p-1", "seed": 1, "successes": BEST,
              "collisions": [1] * 8}]
    return {"stream": "development", "campaign_seed": 1000, "episodes": 2000, "shield": "off",
            "rule": "rank_key", "command": "python benchmarks/seed_spread.py ...",
            "configurations": CONFIGS,
            "candidates": [{**c, "chosen": c["policy"] == chosen} for c in cands]}


def test_the_development_stream_selection_of_the_manifest_is_shown() -> None:
    results = _results(BEST, {"policies/seeds/p-1": BEST})
    results["training"][0]["manifest"] = {"selection": _block()}
    (view,) = seed_spreads(results)
    sel = view["selection"]
    assert sel["state"] == "recorded" and sel["stream"] == "development"
    assert [c["chosen"] for c in sel["candidates"]] == [True, False]
    assert [c["collisions"] for c in sel["candidates"]] == [0, 8]


def test_no_selection_and_a_malformed_one_are_said_so() -> None:
    results = _results(BEST, {"policies/seeds/p-1": BEST})
    assert seed_spreads(results)[0]["selection"] == {"state": "none"}
    bad = _block()
    bad["stream"] = "release"
    results["training"][0]["manifest"] = {"selection": bad}
    sel = seed_spreads(results)[0]["selection"]
    assert sel["state"] == "unreadable" and "selection.stream" in sel["reason"]


def test_the_report_renders_the_selection_beside_the_spread(tmp_path) -> None:
    from assure.report import render_report
    from assure.results import RESULTS_FORMAT
    from assure.safety import (
        check_requirements,
        default_ffa_path,
        default_requirements_path,
        load_ffa,
        load_requirements,
    )

    results = _results(BEST, {"policies/seeds/p-1": BEST})
    results["training"][0]["manifest"] = {"selection": _block()}
    results.update({"format": RESULTS_FORMAT, "campaign": "t", "faults": [],
                    "distinctness": None, "inputs": {}, "code_version": "test"})
    reqs = load_requirements(default_requirements_path())
    out = tmp_path / "report.html"
    render_report(results, check_requirements(reqs, results), load_ffa(default_ffa_path()),
                  reqs, out)
    html = out.read_text(encoding="utf-8")
    assert "How the shipped seed was chosen: on the <b>development</b> stream" in html
    assert "policies/p (seed 0), <b>chosen</b>" in html
