"""Suite YAML: generation from a hand-made file, and every bad input refused cleanly."""

from __future__ import annotations

from pathlib import Path

import pytest

from assure.errors import InputError
from assure.scenarios import generate_suite
from assure.world.suite import load_suite

SMALL = """\
name: small
seed: 3
sizes: [12]
families:
  - family: cul-de-sac
    count: 2
    params: {depth: [3, 4], shape: [U, C]}
  - family: unsolvable
    count: 3
    sizes: [10, [12, 9]]
"""


def write(tmp_path: Path, text: str, name: str = "suite.yaml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def test_counts_sizes_tags_ids_and_determinism(tmp_path):
    path = write(tmp_path, SMALL)
    layouts = generate_suite(path)
    assert len(layouts) == 2 * 4 + 3 * 2
    traps = [lay for lay in layouts if lay.tags[0] == "cul-de-sac"]
    assert {lay.size for lay in traps} == {(12, 12)} and len(traps) == 8
    assert sum("shape=C" in lay.tags and "depth=4" in lay.tags for lay in traps) == 2
    sealed = [lay for lay in layouts if lay.tags[0] == "unsolvable"]
    assert sorted({lay.size for lay in sealed}) == [(10, 10), (12, 9)]
    assert len({lay.id for lay in layouts}) == len(layouts)
    assert generate_suite(path) == layouts
    other = generate_suite(write(tmp_path, SMALL.replace("seed: 3", "seed: 4"), "b.yaml"))
    assert [a.content_hash for a in other] != [a.content_hash for a in layouts]


def test_the_default_edge_case_suite_is_modest_and_names_every_family():
    layouts = generate_suite(Path(__file__).parents[2] / "scenarios" / "edge-cases.yaml")
    assert 100 <= len(layouts) <= 600
    assert {lay.size for lay in layouts} == {(16, 16), (32, 32)}
    from assure.scenarios import FAMILIES

    assert {lay.tags[0] for lay in layouts} == set(FAMILIES)


BAD = [
    ("families: [\n", "not valid YAML at line"),
    ("- 1\n- 2\n", "the top level: must be a mapping"),
    ("colour: red\nfamilies: [{family: maze}]\n", ": colour: unknown key"),
    ("families: []\n", ": families: must be a non-empty list"),
    ("families: [{family: nope}]\n", "families[0].family: unknown family 'nope'"),
    ("families: [{count: 2}]\n", "families[0].family: missing"),
    ("families: [{family: maze, count: 0}]\n", "families[0].count: must be an integer >= 1"),
    ("families: [{family: maze, sizes: [2]}]\n", "families[0].sizes[0]"),
    ("families: [{family: cul-de-sac, params: {depth: 40}}]\n",
     "families[0].params.depth: 40: the trap"),
    ("families: [{family: dense-clutter, params: {density: 1.5}}]\n",
     "families[0].params.density: 1.5: must be a fraction"),
    ("families: [{family: maze}, {family: maze, params: {walls: 3}}]\n",
     "families[1].params.walls: unknown parameter"),
    ("families: [{family: dense-clutter, params: {density: 0.95, min_distance: 12}}]\n",
     "families[0].params.density: no solvable"),
    ("families: [{family: maze}]\ncoverage: [{feature: colour}]\n",
     "coverage[0].feature: 'colour' is not a feature"),
    ("families: [{family: maze}]\ncoverage: [{feature: density, edges: [0.5, 0.1]}]\n",
     "coverage[0].edges: [0.5, 0.1]: must be strictly ascending"),
    ("families: [{family: maze}]\ncoverage: [{feature: density}]\n",
     "coverage[0]: feature 'density' needs edges or values"),
    ("families: [{family: maze}]\ncoverage: [{feature: family}, {cross: [family, solvable]}]\n",
     "coverage[1].cross[1]: 'solvable' is not a feature declared above it"),
    ("families: [{family: maze}]\ncoverage: [{feature: family}, {cross: [family]}]\n",
     "coverage[1].cross: must name two different features"),
]


@pytest.mark.parametrize(("text", "message"), BAD)
def test_bad_suite_yaml_is_one_line_naming_file_and_key(tmp_path, text, message):
    path = write(tmp_path, text)
    with pytest.raises(InputError) as info:
        generate_suite(path)
    text = str(info.value)
    assert text.startswith(str(path)) and message in text and "\n" not in text


def test_cli_generate_writes_the_suite_and_refuses_bad_input_writing_nothing(tmp_path, run_cli):
    out = tmp_path / "out.json"
    res = run_cli("scenarios", "generate", "--suite", str(write(tmp_path, SMALL)),
                  "--out", str(out))
    assert res.code == 0 and "wrote 14 layouts" in res.out
    assert len(load_suite(out)) == 14
    bad_out = tmp_path / "bad.json"
    res = run_cli("scenarios", "generate", "--suite", str(write(tmp_path, BAD[8][0], "b.yaml")),
                  "--out", str(bad_out))
    assert res.code == 2 and "params.depth" in res.err and "Traceback" not in res.err
    assert not bad_out.exists()
