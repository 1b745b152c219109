"""The training-set spec: regenerates exactly what training drew; bad specs are refused."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from assure.distinct import open_training, read_training_spec
from assure.errors import InputError
from assure.world.sampling import CHUNK, LayoutStream, SamplerSpec
from assure.world.suite import save_suite
from assure.world.vecenv import GridVecEnv


def _spec(lessons: list[dict]) -> dict:
    return {"sampler": "assure.world.sampling.LayoutStream", "chunk": CHUNK, "lessons": lessons}


def _regenerated(spec: dict, block: int) -> dict[int, tuple[np.ndarray, ...]]:
    """Per lesson: (blocked, start, goal) as the training set's blocks give them."""
    blocks = list(open_training(spec).blocks(block=block))
    offsets = [b.offset for b in blocks]
    assert offsets == sorted(offsets) and offsets[0] == 0
    out = {}
    for lesson in sorted({b.lesson for b in blocks}):
        mine = [b.batch for b in blocks if b.lesson == lesson]
        out[lesson] = tuple(np.concatenate([getattr(m, a) for m in mine])
                            for a in ("blocked", "start", "goal"))
    return out


def _joined(batches: list) -> tuple[np.ndarray, ...]:
    return tuple(np.concatenate([getattr(b, a) for b in batches])
                 for a in ("blocked", "start", "goal"))


def _same(a: tuple[np.ndarray, ...], b: tuple[np.ndarray, ...]) -> bool:
    return all(np.array_equal(x, y) for x, y in zip(a, b, strict=True))


@pytest.mark.parametrize("block", [CHUNK, 300, 4 * CHUNK + 7])
def test_spec_regenerates_the_streams_exactly(block: int) -> None:
    lessons = [{"lesson": 0, "size": [8, 8], "n_obstacles": 3, "seed": 5, "n_layouts": 1300},
               {"lesson": 1, "size": [12, 9], "n_obstacles": 20, "seed": 6, "n_layouts": 77}]
    got = _regenerated(_spec(lessons), block)
    a = LayoutStream(SamplerSpec((8, 8), 3, 5))
    b = LayoutStream(SamplerSpec((12, 9), 20, 6))
    # Taken the way a training env takes them: in small, uneven bites.
    assert _same(got[0], _joined([a.take(n) for n in (1, 511, 2, 700, 86)]))
    assert _same(got[1], _joined([b.take(77)]))
    assert not _same(got[0], _joined([a.take(1300)]))  # the next ones are other layouts


def test_spec_regenerates_what_a_training_env_drew(monkeypatch: pytest.MonkeyPatch) -> None:
    # A short random-action run of the training VecEnv over two lessons, recording every
    # layout it loaded (first resets and auto-resets), against its own training_set().
    seen: list[tuple[int, object]] = []
    draw = GridVecEnv._draw

    def recording(self: GridVecEnv, n: int):
        batch = draw(self, n)
        seen.append((len(self.lessons) - 1, batch))
        return batch

    monkeypatch.setattr(GridVecEnv, "_draw", recording)
    env = GridVecEnv(16, (8, 8), 4, seed=31, max_steps=12)
    rng = np.random.default_rng(0)
    for _ in range(60):
        env.step(rng.integers(0, 4, env.num_envs))
    env.set_lesson((10, 10), 12, 32, 12)
    for _ in range(40):
        env.step(rng.integers(0, 4, env.num_envs))
    lessons = env.training_set()
    assert [d["lesson"] for d in lessons] == [0, 1]
    got = _regenerated(_spec(lessons), 1000)
    for lesson in (0, 1):
        drawn = [b for i, b in seen if i == lesson]
        assert sum(len(b) for b in drawn) == lessons[lesson]["n_layouts"] > env.num_envs
        assert _same(got[lesson], _joined(drawn))


def test_policy_folder_and_file_paths(tmp_path: Path) -> None:
    spec = _spec([{"lesson": 0, "size": [6, 6], "n_obstacles": 2, "seed": 1, "n_layouts": 9}])
    (tmp_path / "training_set.json").write_text(json.dumps(spec))
    assert open_training(tmp_path).n_layouts == 9
    assert open_training(tmp_path / "training_set.json").spec.lessons[0].seed == 1
    suite = tmp_path / "train.jsonl"
    save_suite(suite, LayoutStream(SamplerSpec((6, 6), 2, 1)).take(4).layouts())
    assert open_training(suite).n_layouts == 4 and open_training(suite).spec is None


GOOD = {"lesson": 0, "size": [16, 16], "n_obstacles": 1, "seed": 3, "n_layouts": 10}


@pytest.mark.parametrize(
    ("spec", "field"),
    [
        ({**_spec([GOOD]), "chunk": CHUNK * 2}, "'chunk'"),
        ({**_spec([GOOD]), "sampler": "numpy.random"}, "'sampler'"),
        (_spec([]), "'lessons'"),
        (_spec([{**GOOD, "size": [16]}]), "lessons[0]: field 'size'"),
        (_spec([{**GOOD, "seed": -1}]), "field 'seed'"),
        (_spec([GOOD, {**GOOD, "n_layouts": "many"}]), "lessons[1]: field 'n_layouts'"),
        (_spec([{k: v for k, v in GOOD.items() if k != "n_obstacles"}]), "'n_obstacles'"),
        (_spec([{**GOOD, "n_obstacles": 255}]), "field 'n_obstacles'"),
        ([1, 2], "expected a JSON object"),
    ],
)
def test_bad_spec_is_refused_in_one_line(tmp_path: Path, spec: object, field: str) -> None:
    path = tmp_path / "training_set.json"
    path.write_text(json.dumps(spec))
    with pytest.raises(InputError) as err:
        read_training_spec(path)
    message = str(err.value)
    assert field in message and str(path) in message and "\n" not in message


def test_unreadable_inputs_are_refused(tmp_path: Path) -> None:
    bad = tmp_path / "training_set.json"
    bad.write_text("{not json")
    with pytest.raises(InputError, match="not valid JSON"):
        read_training_spec(bad)
    with pytest.raises(InputError, match="no such file"):
        open_training(tmp_path / "missing.json")
    (tmp_path / "empty").mkdir()
    with pytest.raises(InputError, match="no such file"):
        read_training_spec(tmp_path / "empty")  # a folder without a spec
    with pytest.raises(InputError, match="cannot read a int"):
        open_training(3)
