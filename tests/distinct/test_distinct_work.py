"""How a training set is split over worker processes: by cost, family lessons first, every
block once, and the same report as one process."""

from __future__ import annotations

from collections import Counter

from assure.distinct import DistinctOptions, check_distinct
from assure.distinct.check import FAMILY_COST, _work
from assure.distinct.spec import read_training_spec
from assure.world.sampling import CHUNK, sample_layouts

FAMILY = {"generator": "assure.scenarios.stream.FamilyStream", "lesson": 1, "size": [16, 16],
          "n_obstacles": 12, "clutter": 12, "seed": 5, "n_layouts": 300,
          "recipes": [{"family": "cul-de-sac",
                       "params": {"depth": 3, "shape": "U", "start": "inside", "width": 3}},
                      {"family": "pocket", "params": {"inside": "goal", "facing": "away"}}]}
SPEC = {"sampler": "assure.world.sampling.LayoutStream", "chunk": CHUNK,
        "lessons": [{"lesson": 0, "size": [16, 16], "n_obstacles": 8, "seed": 3,
                     "n_layouts": 6000}, FAMILY,
                    {"lesson": 2, "size": [8, 8], "n_obstacles": 4, "seed": 4,
                     "n_layouts": 2500}]}


def test_ranges_cover_every_block_once_costliest_first() -> None:
    spec = read_training_spec(SPEC)
    ranges = _work(spec, None, 100, 2)
    blocks = Counter((r.lesson, r.first + i) for r in ranges for i in range(r.count))
    want = {(pos, b) for pos, les in enumerate(spec.lessons)
            for b in range(-(-les.n_layouts // 100))}
    assert set(blocks) == want and set(blocks.values()) == {1}
    # The family lesson's 300 layouts weigh FAMILY_COST times the random ones of its size:
    # its ranges come first, in pieces of one block.
    assert FAMILY_COST > 1
    assert {r.lesson for r in ranges[:3]} == {1} and {r.count for r in ranges[:3]} == {1}


def test_a_split_with_a_family_lesson_gives_the_same_report() -> None:
    late = sample_layouts((16, 16), 8, 6000, 3)
    test = [late.layout(5900), late.layout(10)]
    one = check_distinct(SPEC, test, options=DistinctOptions(block=100)).to_dict()
    two = check_distinct(SPEC, test, options=DistinctOptions(block=100, workers=2)).to_dict()
    assert one == two
    assert one["kinds"]["exact"]["test_layouts"] == 2
