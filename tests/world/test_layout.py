import json
import re

import pytest

from assure.errors import LayoutError
from assure.world.layout import Layout
from assure.world.sampling import LayoutStream, SamplerSpec, sample_layout, sample_layouts
from assure.world.suite import load_suite, save_suite

GOOD = {"size": [5, 4], "obstacles": [[3, 2], [1, 1]], "start": [0, 0], "goal": [4, 3]}


def test_round_trip_sorts_obstacles_and_keeps_optional_keys():
    lay = Layout.from_dict({**GOOD, "id": "a", "tags": ["corridor"], "seed": 7})
    assert lay.obstacles == ((1, 1), (3, 2))
    again = Layout.from_dict(json.loads(lay.to_json()))
    assert again == lay
    assert again.to_dict()["tags"] == ["corridor"]


def test_content_hash_ignores_names_and_obstacle_order():
    a = Layout.from_dict({**GOOD, "id": "a"})
    b = Layout.from_dict({**GOOD, "obstacles": [[1, 1], [3, 2]], "id": "b"})
    c = Layout.from_dict({**GOOD, "goal": [4, 2]})
    assert a.content_hash == b.content_hash != c.content_hash


def test_blocked_grid_is_indexed_x_then_y():
    grid = Layout.from_dict(GOOD).blocked_grid()
    assert grid.shape == (5, 4) and grid[3, 2] and grid[1, 1] and grid.sum() == 2


@pytest.mark.parametrize(
    ("change", "field"),
    [
        ({"start": [3, 2]}, "start"),
        ({"goal": [1, 1]}, "goal"),
        ({"goal": [5, 0]}, "goal"),
        ({"start": [-1, 0]}, "start"),
        ({"goal": [0, 0]}, "goal"),
        ({"obstacles": [[1, 1], [1, 1]]}, "obstacles[1]"),
        ({"obstacles": [[9, 9]]}, "obstacles[0]"),
        ({"size": [0, 4]}, "size"),
        ({"size": [1, 256]}, "size"),  # a grid side of 1: refused (docs/limits.md: 2..256)
        ({"size": [256, 1]}, "size"),
        ({"size": "5x4"}, "size"),
        ({"start": [0.5, 0]}, "start"),
        ({"start": [True, 0]}, "start"),
        ({"tags": "x"}, "tags"),
        ({"colour": 1}, "colour"),
    ],
)
def test_invalid_layouts_name_the_field(change, field):
    with pytest.raises(LayoutError, match=rf"my layout: .*'{re.escape(field)}'"):
        Layout.from_dict({**GOOD, **change}, "my layout")


def test_missing_field_is_named():
    data = dict(GOOD)
    del data["goal"]
    with pytest.raises(LayoutError, match="missing field 'goal'"):
        Layout.from_dict(data)


@pytest.mark.parametrize("suffix", [".json", ".jsonl"])
def test_suite_round_trip(tmp_path, suffix):
    layouts = sample_layouts((8, 8), 10, 5, seed=3).layouts()
    path = save_suite(tmp_path / f"s{suffix}", layouts)
    assert load_suite(path) == layouts


def test_suite_errors_name_file_and_layout(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps({"layouts": [GOOD, {**GOOD, "id": "x", "goal": [1, 1]}]}))
    with pytest.raises(LayoutError, match=r"bad.json: layout 1 \(id 'x'\): field 'goal'"):
        load_suite(path)
    lines = tmp_path / "bad.jsonl"
    lines.write_text(json.dumps(GOOD) + "\n{not json\n")
    with pytest.raises(LayoutError, match="bad.jsonl: line 2 is not valid JSON"):
        load_suite(lines)


def test_sampler_is_reproducible_and_valid():
    a = sample_layouts((16, 16), 32, 600, seed=11)
    b = sample_layouts((16, 16), 32, 600, seed=11)
    c = sample_layouts((16, 16), 32, 600, seed=12)
    assert (a.blocked == b.blocked).all() and (a.start == b.start).all()
    assert not (a.blocked == c.blocked).all()
    assert (a.blocked.sum(axis=(1, 2)) == 32).all()
    for lay in a.layouts()[:50]:  # validation runs in Layout.create
        assert lay.start != lay.goal


def test_stream_takes_are_a_prefix_of_one_sequence():
    whole = LayoutStream(SamplerSpec((10, 10), 5, 4)).take(1100)
    stream = LayoutStream(SamplerSpec((10, 10), 5, 4))
    parts = [stream.take(n) for n in (3, 600, 497)]
    joined = [lay for p in parts for lay in p.layouts()]
    assert joined == whole.layouts()
    assert stream.n_drawn == 1100


def test_sampler_is_uniform_over_cells():
    batch = sample_layouts((4, 4), 3, 16_000, seed=0)
    freq = batch.blocked.mean(axis=0)
    assert abs(freq - 3 / 16).max() < 0.02
    starts = batch.start[:, 0] * 4 + batch.start[:, 1]
    counts = [(starts == i).sum() for i in range(16)]
    assert min(counts) > 800 and max(counts) < 1200


def test_sample_layout_records_its_seed():
    assert sample_layout((8, 8), 4, seed=5).seed == 5
