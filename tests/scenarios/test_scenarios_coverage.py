"""Coverage counts on a hand-made suite; the default suite covers all its bins; gap filling."""

from __future__ import annotations

import json
from pathlib import Path

from assure.scenarios import coverage_report, fill_gaps, generate_suite
from assure.scenarios.coverage import coverage_of
from assure.scenarios.suite_spec import BinSpec
from assure.world.layout import Layout
from assure.world.suite import load_suite, save_suite

EDGE = Path(__file__).parents[2] / "scenarios" / "edge-cases.yaml"


def hand_made() -> list[Layout]:
    return [
        Layout.create([5, 5], [], [0, 0], [4, 4], tags=["open-field"]),  # NE, density 0
        Layout.create([5, 5], [[2, y] for y in range(4)], [0, 0], [4, 0], tags=["wall-gap"]),
        Layout.create([5, 5], [[1, 2], [3, 2], [2, 1], [2, 3]], [0, 0], [2, 2]),  # sealed
    ]


BINS = (
    BinSpec("family", None, ("open-field", "wall-gap", "maze")),
    BinSpec("density", (0.0, 0.1, 0.2, 1.0), None),
    BinSpec("solvable", None, (True, False)),
    BinSpec("detour_ratio", (1.0, 2.0, 5.0), None),
)


def test_counts_covered_uncovered_and_percent():
    rep = coverage_of(hand_made(), BINS)
    assert rep.n_layouts == 3
    assert rep.counts == {
        "family = open-field": 1, "family = wall-gap": 1, "family = maze": 0,
        "density in [0, 0.1)": 1, "density in [0.1, 0.2)": 2, "density in [0.2, 1]": 0,
        "solvable = true": 2, "solvable = false": 1,
        "detour_ratio in [1, 2)": 1, "detour_ratio in [2, 5]": 1,  # NaN (unsolvable) in none
    }
    assert rep.uncovered == ("family = maze", "density in [0.2, 1]")
    assert rep.percent == 100.0 * 8 / 10
    assert json.loads(json.dumps(rep.to_dict()))["n_bins"] == 10


def test_cross_bins_count_pairs():
    cross = BinSpec("family x solvable", None, None, (BINS[0], BINS[2]))
    rep = coverage_of(hand_made(), (cross,))
    assert len(rep.counts) == 6
    assert rep.counts["family = open-field & solvable = true"] == 1
    assert rep.counts["family = wall-gap & solvable = true"] == 1
    assert rep.counts["family = open-field & solvable = false"] == 0
    assert sum(rep.counts.values()) == 2  # the sealed layout is untagged: in no family bin


def test_default_edge_case_suite_covers_every_declared_bin():
    rep = coverage_report(generate_suite(EDGE), EDGE)
    assert rep.uncovered == () and rep.percent == 100.0 and len(rep.counts) >= 30


def test_fill_gaps_aims_at_uncovered_bins(tmp_path):
    suite = tmp_path / "s.yaml"
    suite.write_text(
        "sizes: [12]\nfamilies: [{family: open-field, count: 2}, {family: maze}]\n"
        "coverage:\n  - {feature: family}\n  - {feature: density, edges: [0, 0.05, 0.25, 1]}\n"
    )
    only_open = [lay for lay in generate_suite(suite) if lay.tags[0] == "open-field"]
    before = coverage_report(only_open, suite)
    assert "family = maze" in before.uncovered
    added = fill_gaps(only_open, suite, seed=1)
    after = coverage_report(only_open + added, suite)
    assert added and all("fill-gaps" in lay.tags for lay in added)
    assert set(after.uncovered) < set(before.uncovered)
    assert "family = maze" in after.covered


def test_cli_coverage_text_and_json(tmp_path, run_cli):
    path = tmp_path / "hand.json"
    save_suite(path, hand_made())
    res = run_cli("scenarios", "coverage", str(path), "--json")
    data = json.loads(res.out)
    assert res.code == 0 and data["n_layouts"] == 3 and "family = maze" in data["uncovered"]
    res = run_cli("scenarios", "coverage", str(path))
    assert res.code == 0 and "bins covered" in res.out
    res = run_cli("scenarios", "coverage", str(tmp_path / "missing.json"))
    assert res.code == 2 and "no such file" in res.err


def test_cli_fill_gaps_writes_suite_plus_fillers(tmp_path, run_cli):
    suite = tmp_path / "s.yaml"
    suite.write_text("sizes: [10]\nfamilies: [{family: open-field}, {family: unsolvable}]\n"
                     "coverage: [{feature: family}, {feature: solvable, values: [true, false]}]\n")
    path = tmp_path / "open.json"
    save_suite(path, [lay for lay in generate_suite(suite) if lay.tags[0] == "open-field"])
    out = tmp_path / "filled.json"
    res = run_cli("scenarios", "coverage", str(path), "--suite", str(suite), "--json",
                  "--fill-gaps", str(out))
    data = json.loads(res.out)
    assert res.code == 0 and data["uncovered"] == [] and data["filled"] >= 1
    assert len(load_suite(out)) == 1 + data["filled"]
    res = run_cli("scenarios", "coverage", str(path), "--fill-gaps", str(tmp_path / "x.json"))
    assert res.code == 2 and "--suite" in res.err


def test_fill_gaps_reaches_cross_bins(tmp_path):
    suite = tmp_path / "s.yaml"
    suite.write_text(
        "sizes: [10, 12]\nfamilies: [{family: open-field}, {family: pocket}]\n"
        "coverage:\n  - {feature: family}\n  - {feature: grid_size, values: [10, 12]}\n"
        "  - {cross: [family, grid_size]}\n"
    )
    start = [lay for lay in generate_suite(suite) if lay.size == (10, 10)]
    before = coverage_report(start, suite)
    assert before.uncovered == ("grid_size = 12", "family = open-field & grid_size = 12",
                                "family = pocket & grid_size = 12")
    after = coverage_report(start + fill_gaps(start, suite, seed=2), suite)
    assert after.uncovered == ()
