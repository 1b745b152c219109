"""The scenario family interface: a parametric, seeded generator of layouts.

A family builds a :class:`Draft` in its own canonical orientation (usually: start to the
west, goal to the east); :meth:`Family.generate` then applies a random rotation or
reflection, checks solvability against what the family promises, and tags the layout
with the family's name and every parameter, so a suite can say what each layout holds.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from assure.errors import InputError
from assure.world.geometry import is_solvable
from assure.world.layout import Layout

Cell = tuple[int, int]
Size = tuple[int, int]


class ParamError(InputError):
    """A family parameter that is unknown, of the wrong type, or cannot be met."""

    def __init__(self, key: str, text: str) -> None:
        self.key = key
        """The parameter's name."""
        self.text = text
        """What is wrong and the fix."""
        super().__init__(f"params.{key}: {text}")


@dataclass(frozen=True)
class Draft:
    """A family's layout before symmetry and validation."""

    size: Size
    """Grid width and height."""
    obstacles: frozenset[Cell]
    """Blocked cells (may include off-grid cells, which are dropped)."""
    start: Cell
    """Start cell."""
    goal: Cell
    """Goal cell."""


def need(ok: bool, key: str, text: str) -> None:
    """Raise ParamError(key, text) unless ``ok`` (a check, never stripped by ``-O``)."""
    if not ok:
        raise ParamError(key, text)


class Family(ABC):
    """A parametric, seeded generator of layouts of one kind of situation."""

    name: ClassVar[str]
    """The family's name, first tag of its layouts."""
    solvable: ClassVar[bool] = True
    """What every layout of the family promises: the goal reachable (or not)."""
    defaults: ClassVar[dict[str, Any]] = {}
    """Every parameter with its default; the default's type is the parameter's type."""
    choices: ClassVar[dict[str, tuple[str, ...]]] = {}
    """Allowed values of the string parameters."""
    symmetric: ClassVar[bool] = True
    """Apply a random rotation/reflection to the canonical draft."""
    max_tries: ClassVar[int] = 50
    """Drafts tried before giving up on the family's promise."""
    retry_key: ClassVar[str] = ""
    """The parameter to blame when no try keeps the promise."""
    untagged: ClassVar[tuple[str, ...]] = ()
    """Parameters added after suites were written: tagged only away from their default, so
    those suites regenerate byte for byte."""

    def resolve(self, params: Mapping[str, Any] | None) -> dict[str, Any]:
        """Defaults merged with ``params``, each value type-checked."""
        params = dict(params or {})
        unknown = sorted(set(params) - set(self.defaults))
        if unknown:
            known = ", ".join(self.defaults) or "none"
            raise ParamError(unknown[0], f"unknown parameter of {self.name} (known: {known})")
        out = dict(self.defaults)
        for key, value in params.items():
            out[key] = _typed(key, value, self.defaults[key], self.choices.get(key))
        return out

    def check(self, size: Size, p: dict[str, Any]) -> None:  # noqa: B027 (optional hook)
        """Refuse parameters that cannot fit ``size`` (ParamError naming the key)."""

    @abstractmethod
    def build(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft | None:
        """One draft in the canonical orientation (None: this try failed, try again)."""

    def generate(
        self, size: Size, params: Mapping[str, Any] | None, seed: int, ident: str | None = None
    ) -> Layout:
        """A validated, tagged layout; the same (size, params, seed) gives the same layout."""
        draft, p = self._draft(size, params, seed)
        return self._layout(draft, p, seed, ident)

    def generate_grid(self, size: Size, params: Mapping[str, Any] | None, seed: int
                      ) -> tuple[np.ndarray, Cell, Cell]:
        """``generate``'s layout as (blocked grid (W, H), start, goal), without building the
        Layout (a training stream regenerates hundreds of thousands: the validation of its
        obstacle list cost a third of the time). A draft the Layout would refuse is refused
        here too."""
        draft, p = self._draft(size, params, seed)
        return self._grid(draft, p, seed)

    def _grid(self, draft: Draft, p: dict[str, Any], seed: int
              ) -> tuple[np.ndarray, Cell, Cell]:
        cells = _cells(draft)
        if len(set(cells)) != len(cells) or draft.start == draft.goal:
            self._layout(draft, p, seed, None)  # raises the Layout's own error
        grid = np.zeros(draft.size, dtype=bool)
        if cells:
            xs, ys = zip(*cells, strict=True)
            grid[list(xs), list(ys)] = True
        return grid, draft.start, draft.goal

    def _draft(self, size: Size, params: Mapping[str, Any] | None, seed: int
               ) -> tuple[Draft, dict[str, Any]]:
        """The first draft of the seed's tries that keeps the family's promise, and the
        resolved parameters; ParamError when none does."""
        size, p, rng, draft = self._first_try(size, params, seed)
        if draft is not None and draft_solvable(draft) == self.solvable:
            return draft, p
        return self._more_tries(size, p, rng), p

    def _first_try(self, size: Size, params: Mapping[str, Any] | None, seed: int
                   ) -> tuple[Size, dict[str, Any], np.random.Generator, Draft | None]:
        """The checked size and parameters, the seed's generator and its first draft
        (None: that try failed), before the solvability check."""
        size = (int(size[0]), int(size[1]))
        p = self.resolve(params)
        if min(size) < 3:
            raise ParamError("size", f"{size[0]}x{size[1]}: families need at least 3x3")
        self.check(size, p)
        rng = np.random.default_rng(seed)
        return size, p, rng, self._try(size, p, rng)

    def _try(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft | None:
        draft = self.build(size, p, rng)
        if draft is not None and self.symmetric:
            draft = random_symmetry(draft, rng)
        return draft

    def _more_tries(self, size: Size, p: dict[str, Any], rng: np.random.Generator) -> Draft:
        """Tries 2 to ``max_tries`` (the first one failed), drawn from the same ``rng``."""
        for _ in range(self.max_tries - 1):
            draft = self._try(size, p, rng)
            if draft is not None and draft_solvable(draft) == self.solvable:
                return draft
        promise = "solvable" if self.solvable else "unsolvable"
        key = self.retry_key or next(iter(self.defaults), "size")
        raise ParamError(
            key,
            f"no {promise} {self.name} layout in {self.max_tries} tries on a "
            f"{size[0]}x{size[1]} grid with {key}={p.get(key)}; relax {key} or enlarge the grid",
        )

    def tags(self, p: dict[str, Any]) -> tuple[str, ...]:
        """The family's name, then ``key=value`` for every parameter (see ``untagged``)."""
        shown = {k: v for k, v in p.items()
                 if k not in self.untagged or v != self.defaults[k]}
        return (self.name, *(f"{k}={param_text(v)}" for k, v in shown.items()))

    def _layout(self, draft: Draft, p: dict[str, Any], seed: int, ident: str | None) -> Layout:
        return Layout.create(list(draft.size), sorted(_cells(draft)), draft.start, draft.goal,
                             id=ident, tags=list(self.tags(p)), seed=seed)


def _cells(draft: Draft) -> list[Cell]:
    """The draft's obstacles on the grid, start and goal left free."""
    w, h = draft.size
    return [c for c in draft.obstacles
            if 0 <= c[0] < w and 0 <= c[1] < h and c not in (draft.start, draft.goal)]


def param_text(value: Any) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    return f"{value:g}" if isinstance(value, float) else str(value)


def _typed(key: str, value: Any, default: Any, choices: tuple[str, ...] | None) -> Any:
    """``value`` checked against the type of ``default`` (ints accepted for floats)."""
    if isinstance(default, bool):
        need(isinstance(value, bool), key, f"must be true or false, got {value!r}")
        return value
    if isinstance(default, int):
        ok = isinstance(value, int | np.integer) and not isinstance(value, bool)
        need(ok, key, f"must be an integer, got {value!r}")
        return int(value)
    if isinstance(default, float):
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        need(ok and np.isfinite(value), key, f"must be a number, got {value!r}")
        return float(value)
    if choices is not None:
        need(value in choices, key, f"must be one of {', '.join(choices)}, got {value!r}")
    return value


def draft_solvable(draft: Draft) -> bool:
    """Can the draft's start reach its goal (off-grid obstacles ignored)."""
    return bool(drafts_solvable([draft])[0])


def drafts_solvable(drafts: Sequence[Draft]) -> np.ndarray:
    """:func:`draft_solvable` for drafts of one grid size, in one labelling pass."""
    w, h = drafts[0].size
    grid = np.zeros((len(drafts), w, h), dtype=bool)
    for i, draft in enumerate(drafts):
        for x, y in draft.obstacles:
            if 0 <= x < w and 0 <= y < h:
                grid[i, x, y] = True
        grid[i, draft.start[0], draft.start[1]] = False
        grid[i, draft.goal[0], draft.goal[1]] = False
    return is_solvable(grid, np.array([d.start for d in drafts]).reshape(-1, 2),
                       np.array([d.goal for d in drafts]).reshape(-1, 2))


def generate_grids(jobs: Sequence[tuple[Family, Mapping[str, Any] | None, int]], size: Size
                   ) -> list[tuple[np.ndarray, Cell, Cell]]:
    """``family.generate_grid(size, params, seed)`` for every job, the same grids: each
    job's first draft is checked for solvability in one batched labelling (most first
    drafts keep the promise); a job whose first draft fails goes on as generate_grid does,
    with the same generator."""
    firsts = [fam._first_try(size, params, seed) for fam, params, seed in jobs]
    drafted = [i for i, first in enumerate(firsts) if first[3] is not None]
    flags = np.zeros(len(jobs), dtype=bool)
    if drafted:
        flags[drafted] = drafts_solvable([firsts[i][3] for i in drafted])  # type: ignore[misc]
    out = []
    for (fam, _, seed), (checked, p, rng, draft), ok in zip(jobs, firsts, flags, strict=True):
        if draft is None or bool(ok) != fam.solvable:
            draft = fam._more_tries(checked, p, rng)
        out.append(fam._grid(draft, p, seed))
    return out


def transform_cell(cell: Cell, size: Size, code: int) -> Cell:
    """One of the 8 symmetries of the square (bit 0 flips x, bit 1 flips y, bit 2 swaps)."""
    x, y = cell
    w, h = size
    if code & 1:
        x = w - 1 - x
    if code & 2:
        y = h - 1 - y
    if code & 4:
        x, y = y, x
    return x, y


def random_symmetry(draft: Draft, rng: np.random.Generator) -> Draft:
    """The draft under a random symmetry (swaps only on square grids, so size is kept)."""
    w, h = draft.size
    code = int(rng.integers(8 if w == h else 4))
    t = lambda c: transform_cell(c, draft.size, code)  # noqa: E731
    return Draft(draft.size, frozenset(map(t, draft.obstacles)), t(draft.start), t(draft.goal))
