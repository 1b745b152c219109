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
