"""The curriculum file: defaults as the paper has them; bad files refused in one line."""

from __future__ import annotations

from pathlib import Path

import pytest

from assure.errors import InputError
from assure.training.config import DEFAULT_CURRICULUM, load_curriculum


def test_shipped_curriculum_is_the_papers() -> None:
    cur = load_curriculum(DEFAULT_CURRICULUM)
    assert [(ls.size, ls.n_obstacles) for ls in cur.lessons] == [
        ((16, 16), 1), ((16, 16), 4), ((16, 16), 8), ((16, 16), 16), ((16, 16), 32),
        ((32, 32), 32),
    ]
    hp = cur.hyperparameters
    assert (hp.ent_coef, hp.gamma, hp.gae_lambda, hp.clip_range, hp.learning_rate) == (
        2.5e-3, 0.99, 0.95, 0.2, 3.0e-4)
    assert cur.network.net_arch == (64, 64) and cur.rule.window_steps == 10_000


def test_budget_scale_multiplies_lessons() -> None:
    cur = load_curriculum()
    half = cur.scaled(0.5)
    assert [ls.steps for ls in half.lessons] == [round(ls.steps / 2) for ls in cur.lessons]
    assert half.rule.window_steps == 5_000
    with pytest.raises(InputError, match="budget-scale"):
        cur.scaled(0)


@pytest.mark.parametrize("text,field", [
    ("lessons: []", "at least one lesson"),
    ("lessons: [{size: [16, 16], n_obstacles: 300, steps: 10}]", "lessons\\[0\\]"),
    ("lessons: [{size: 16, n_obstacles: 1, steps: 10}]", "lessons\\[0\\].size"),
    ("lessons: [{size: [8, 8], steps: 10}]", "n_obstacles"),
    ("rule: {window: 5}\nlessons: [{size: [8, 8], n_obstacles: 1, steps: 10}]", "rule"),
    ("hyperparameters: {gamma: high}\nlessons: [{size: [8, 8], n_obstacles: 1, steps: 10}]",
     "hyperparameters.gamma"),
    ("lessons: [oops", "not valid YAML"),
])
def test_bad_curriculum_files_name_the_field(tmp_path: Path, text: str, field: str) -> None:
    path = tmp_path / "c.yaml"
    path.write_text(text)
    with pytest.raises(InputError, match=field) as info:
        load_curriculum(path)
    assert str(path) in str(info.value) and "\n" not in str(info.value)


def test_missing_file_is_an_input_error(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such curriculum"):
        load_curriculum(tmp_path / "nope.yaml")


@pytest.mark.parametrize("extra,field", [
    ("learning_rate: 0", "learning_rate"), ("learning_rate: 1.5", "learning_rate"),
    ("ent_coef: -0.1", "ent_coef"), ("ent_coef: high", "ent_coef"),
])
def test_bad_lesson_overrides_are_refused(tmp_path: Path, extra: str, field: str) -> None:
    path = tmp_path / "c.yaml"
    path.write_text(f"lessons: [{{size: [8, 8], n_obstacles: 1, steps: 10, {extra}}}]")
    with pytest.raises(InputError, match=f"lessons\\[0\\].{field}"):
        load_curriculum(path)


def test_polish_curriculum_lowers_rate_and_entropy_only_in_its_closing_lesson() -> None:
    cur = load_curriculum(Path(DEFAULT_CURRICULUM).parent / "curriculum-polish.yaml")
    *body, last = cur.lessons
    assert all(ls.learning_rate is None and ls.ent_coef is None for ls in body)
    assert last.learning_rate < cur.hyperparameters.learning_rate
    assert last.ent_coef < cur.hyperparameters.ent_coef
