"""check_distinct: each kind of copy is caught by the right check; independent sets pass."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from assure.distinct import DistinctOptions, DistinctThresholds, check_distinct
from assure.distinct.symmetry import SYMMETRIES, map_cells
from assure.errors import InputError
from assure.world.layout import Layout
from assure.world.sampling import CHUNK, sample_layouts


def transformed(lay: Layout, name: str, ident: str | None = None) -> Layout:
    """The layout under a symmetry, built cell by cell through map_cells."""

    def cell(c: tuple[int, int]) -> list[int]:
        x, y = map_cells(name, np.array(c[0]), np.array(c[1]), lay.size)
        return [int(x), int(y)]

    size = list(lay.size[::-1]) if name in ("rot90", "rot270", "transpose",
                                            "anti_transpose") else list(lay.size)
    return Layout.create(size, [cell(c) for c in lay.obstacles], cell(lay.start),
                         cell(lay.goal), id=ident or f"{name}({lay.label})")


def one_moved(lay: Layout, ident: str = "moved") -> Layout:
    """The layout with its first obstacle moved to the first free cell."""
    taken = set(lay.obstacles) | {lay.start, lay.goal}
    free = next((x, y) for x in range(lay.size[0]) for y in range(lay.size[1])
                if (x, y) not in taken)
    return Layout.create(list(lay.size), [free, *lay.obstacles[1:]], lay.start, lay.goal,
                         id=ident)


def swapped(lay: Layout, ident: str = "swapped") -> Layout:
    """The layout with start and goal exchanged."""
    return Layout.create(list(lay.size), lay.obstacles, lay.goal, lay.start, id=ident)


SPEC = {"sampler": "assure.world.sampling.LayoutStream", "chunk": CHUNK,
        "lessons": [{"lesson": 0, "size": [16, 16], "n_obstacles": 4, "seed": 21,
                     "n_layouts": 700},
                    {"lesson": 1, "size": [16, 16], "n_obstacles": 32, "seed": 22,
                     "n_layouts": 1300}]}


@pytest.fixture(scope="module")
def train() -> list[Layout]:
    """The spec's layouts, as stored layouts (the same set two ways)."""
    return (sample_layouts((16, 16), 4, 700, 21).layouts()
            + sample_layouts((16, 16), 32, 1300, 22).layouts())


def _kinds_of(report, index: int) -> set[str]:
    return {e.kind for e in report.examples if e.test_index == index}


def test_each_copy_is_caught_by_its_check(train: list[Layout]) -> None:
    base = train[800]  # lesson 1: 32 obstacles, so one moved obstacle keeps J = 31/33
    cases = [("exact", train[900], "identity")]
    cases += [("symmetric", transformed(train[1000 + i], name), name)
              for i, name in enumerate(SYMMETRIES[1:])]
    cases += [("near", one_moved(base), "identity"),
              ("obstacle_only", swapped(train[1100]), "identity")]
    fresh = sample_layouts((16, 16), 32, 50, seed=999).layouts()
    test = [lay for _, lay, _ in cases] + fresh
    report = check_distinct(SPEC, test, options=DistinctOptions(n_examples=10))
    by_test = {e.test_index: e for e in report.examples}
    for i, (kind, _, symmetry) in enumerate(cases):
        assert by_test[i].kind == kind, (i, kind, by_test[i])
        assert by_test[i].symmetry == symmetry
    assert by_test[len(cases) - 1].note == "start and goal swapped"
    assert by_test[len(cases) - 2].jaccard == pytest.approx(31 / 33)
    assert all(_kinds_of(report, i) == set() for i in range(len(cases), len(test)))
    assert report.kinds["exact"].test_layouts == 1
    assert report.kinds["symmetric"].test_layouts == 7
    assert report.kinds["near"].test_layouts == 1
    assert report.kinds["obstacle_only"].test_layouts == 1
    assert not report.distinct and report.verdict == "not distinct"


def test_examples_name_the_training_layout(train: list[Layout]) -> None:
    test = [transformed(train[750], "rot270")]
    report = check_distinct(SPEC, test)
    (ex,) = report.examples
    assert (ex.train_index, ex.train_lesson, ex.train_label) == (750, 1, "22:50")
    assert transformed(train[ex.train_index], ex.symmetry).content_hash == test[0].content_hash


def test_stored_suite_and_spec_give_the_same_counts(train: list[Layout]) -> None:
    test = [train[5], transformed(train[1500], "flip_y")] + sample_layouts(
        (16, 16), 4, 300, seed=7).layouts()
    a = check_distinct(SPEC, test).to_dict()
    b = check_distinct(train, test).to_dict()
    assert a["kinds"] == b["kinds"]
    assert a["kinds"]["exact"]["test_layouts"] >= 1


def test_independent_samples_of_other_sizes_are_distinct() -> None:
    test = sample_layouts((24, 24), 32, 300, seed=3).layouts() + sample_layouts(
        (16, 20), 8, 100, seed=4).layouts()
    report = check_distinct(SPEC, test)
    assert report.distinct and report.passed
    assert report.verdict == "distinct"
    assert report.n_test_comparable == 0
    assert all(k.test_layouts == 0 and k.pairs == 0 for k in report.kinds.values())
    density = next(r for r in report.features if r.feature == "density")
    assert density.ks_statistic > 0.5 and density.p_value < 1e-6  # the table says so


def test_disjoint_seeds_are_no_proof_of_distinctness() -> None:
    # One obstacle on 16x16 has 256 * 255 * 254 layouts: 20,000 draws make repeats likely.
    spec = {**SPEC, "lessons": [{"lesson": 0, "size": [16, 16], "n_obstacles": 1, "seed": 1,
                                 "n_layouts": 20_000}]}
    test = sample_layouts((16, 16), 1, 3000, seed=2).layouts()
    report = check_distinct(spec, test, options=DistinctOptions(near=False))
    assert report.kinds["symmetric"].test_layouts > 0
    assert report.kinds["obstacle_only"].fraction > 0.9
    assert not report.distinct


def _brute_counts(train: list[Layout], test: list[Layout], jac: float) -> dict[str, int]:
    """Per kind, test layouts with at least one training layout of it (slow, obvious)."""

    def images(lay: Layout) -> list[Layout]:
        return [transformed(lay, name) for name in SYMMETRIES]

    def near(t: Layout, img: Layout) -> bool:
        a, b = set(t.obstacles), set(img.obstacles)
        if not a or not b or a == b or t.size != img.size:
            return False
        ends = max(abs(np.subtract(t.start, img.start)).max(),
                   abs(np.subtract(t.goal, img.goal)).max())
        return len(a & b) / len(a | b) >= jac and ends <= 1

    hit = {k: 0 for k in ("exact", "symmetric", "near", "obstacle_only")}
    for s in test:
        imgs = images(s)
        full = [(i.size, i.obstacles, i.start, i.goal) for i in imgs]
        kinds = set()
        for t in train:
            key = (t.size, t.obstacles, t.start, t.goal)
            if key == full[0]:
                kinds.add("exact")
            elif key in full:
                kinds.add("symmetric")
            elif any((t.size, t.obstacles) == f[:2] for f in full):
                kinds.add("obstacle_only")
            if any(near(t, i) for i in imgs):
                kinds.add("near")
        for k in kinds:
            hit[k] += 1
    return hit


def test_counts_agree_with_brute_force() -> None:
    # 10x10 with 20 obstacles: one moved obstacle is J = 19/21, found by the sketch with
    # probability 1 - 1e-5; a 5x5 lesson with 2 obstacles makes every other kind common.
    train = (sample_layouts((5, 5), 2, 150, 1).layouts()
             + sample_layouts((10, 10), 20, 60, 2).layouts())
    test = sample_layouts((5, 5), 2, 40, 3).layouts() + [
        one_moved(t, f"m{i}") for i, t in enumerate(train[150:170])]
    test += [transformed(train[i], name) for i, name in enumerate(SYMMETRIES[1:], 10)]
    test += [transformed(one_moved(t, f"r{i}"), name, f"r{i}")
             for i, (t, name) in enumerate(zip(train[170:180], itertools.cycle(SYMMETRIES)))]
    report = check_distinct(train, test, DistinctThresholds(near_jaccard=0.85))
    got = {k: v.test_layouts for k, v in report.kinds.items()}
    assert got == _brute_counts(train, test, 0.85)
    assert got["near"] >= 30 and got["obstacle_only"] > 0 and got["symmetric"] > 0


def test_limit_compares_only_the_first_layouts(train: list[Layout]) -> None:
    test = [train[100], train[1900]]
    report = check_distinct(SPEC, test, limit=1000)
    assert (report.n_train, report.n_train_total) == (1000, 2000)
    assert report.kinds["exact"].test_layouts == 1
    assert [e.test_index for e in report.examples if e.kind == "exact"] == [0]


def test_small_blocks_give_the_same_report(train: list[Layout]) -> None:
    test = [train[3], transformed(train[1999], "anti_transpose"), one_moved(train[1234])]
    big = check_distinct(SPEC, test).to_dict()
    small = check_distinct(SPEC, test, options=DistinctOptions(block=CHUNK // 2)).to_dict()
    assert big == small


def test_thresholds_decide_the_verdict(train: list[Layout]) -> None:
    test = [train[10]] + sample_layouts((16, 16), 32, 99, seed=77).layouts()
    strict = check_distinct(SPEC, test)
    lenient = check_distinct(SPEC, test, DistinctThresholds(max_exact_fraction=0.02))
    assert strict.kinds["exact"].fraction == pytest.approx(0.01)
    assert not strict.passed and lenient.passed
    picky = check_distinct(SPEC, test, DistinctThresholds(max_exact_fraction=None,
                                                          max_ks_statistic=0.0))
    assert picky.distinct and picky.representative is False and not picky.passed


def test_workers_give_the_same_report(train: list[Layout]) -> None:
    spec = {**SPEC, "lessons": SPEC["lessons"] + [
        {"lesson": 2, "size": [16, 16], "n_obstacles": 1, "seed": 23, "n_layouts": 900}]}
    test = [train[3], transformed(train[1999], "rot90"), one_moved(train[1234]),
            swapped(train[650])] + sample_layouts((16, 16), 1, 200, seed=8).layouts()
    opts = DistinctOptions(block=400)
    one = check_distinct(spec, test, options=opts).to_dict()
    two = check_distinct(spec, test, options=DistinctOptions(block=400, workers=2)).to_dict()
    assert one == two
    assert one["kinds"]["obstacle_only"]["test_layouts"] > 100


@pytest.mark.parametrize(
    ("train_arg", "test_arg", "needle"),
    [
        (SPEC, [], "test set"),
        (SPEC, ["not a layout"], "test set"),
        ([], sample_layouts((4, 4), 1, 2, 1).layouts(), "no layouts"),
        ({**SPEC, "chunk": 7}, sample_layouts((4, 4), 1, 2, 1).layouts(), "'chunk'"),
    ],
)
def test_bad_arguments_raise_input_error(train_arg, test_arg, needle: str) -> None:
    with pytest.raises(InputError, match=needle):
        check_distinct(train_arg, test_arg)
    with pytest.raises(InputError, match="limit"):
        check_distinct(SPEC, sample_layouts((4, 4), 1, 2, 1).layouts(), limit=0)


def test_non_square_grids_match_across_a_quarter_turn() -> None:
    # A rotated 4x7 layout is a 7x4 one: it must still be found, and brute force agrees.
    train = sample_layouts((4, 7), 10, 80, 5).layouts()
    test = [transformed(t, name) for t, name in zip(train[:16], SYMMETRIES * 2, strict=True)]
    test += [transformed(one_moved(t, f"n{i}"), "rot90", f"n{i}")
             for i, t in enumerate(train[20:30])]
    test += sample_layouts((7, 4), 10, 30, 6).layouts()
    report = check_distinct(train, test, DistinctThresholds(near_jaccard=0.8))
    got = {k: v.test_layouts for k, v in report.kinds.items()}
    assert got == _brute_counts(train, test, 0.8)
    assert got["exact"] + got["symmetric"] >= 16


def test_a_split_within_lessons_gives_the_same_report(train: list[Layout]) -> None:
    # One 2400-layout lesson at block 100 is 24 blocks: 12 workers' ranges of two blocks
    # each start their streams mid-way (skip), and the examples come from the later ones.
    spec = {**SPEC, "lessons": [{"lesson": 0, "size": [16, 16], "n_obstacles": 4,
                                 "seed": 21, "n_layouts": 2400}]}
    late = sample_layouts((16, 16), 4, 2400, 21).layouts()
    test = [late[2100], transformed(late[1500], "rot180"), swapped(late[2399])]
    one = check_distinct(spec, test, options=DistinctOptions(block=100)).to_dict()
    many = check_distinct(spec, test, options=DistinctOptions(block=100, workers=2)).to_dict()
    assert one == many
    assert sorted(e["train_index"] for e in one["examples"]) == [1500, 2100, 2399]


def test_an_index_is_reused_and_batches_stand_for_layouts(train: list[Layout]) -> None:
    from assure.distinct import index_tests

    batch = sample_layouts((16, 16), 32, 300, 22)  # the second lesson's first layouts
    suite = [transformed(train[5], "transpose"), one_moved(train[800])]
    flat = check_distinct(SPEC, batch.layouts() + suite).to_dict()
    indexed = index_tests([batch, *suite])
    assert check_distinct(SPEC, indexed).to_dict() == flat
    assert check_distinct(train, indexed).to_dict()["kinds"] == flat["kinds"]
    assert flat["kinds"]["exact"]["test_layouts"] == 300


def test_an_index_built_for_other_near_settings_is_refused(train: list[Layout]) -> None:
    from assure.distinct import index_tests

    indexed = index_tests(train[:50], DistinctThresholds(near_jaccard=0.9))
    with pytest.raises(InputError, match="near-duplicate settings"):
        check_distinct(SPEC, indexed, DistinctThresholds(near_jaccard=0.8))
    with pytest.raises(InputError, match="near-duplicate settings"):
        check_distinct(SPEC, indexed, DistinctThresholds(near_jaccard=0.9),
                       options=DistinctOptions(near=False))
    assert check_distinct(SPEC, indexed, DistinctThresholds(near_jaccard=0.9)).n_test == 50
