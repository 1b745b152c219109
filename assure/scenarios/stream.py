"""FamilyStream: an endless, reproducible sequence of scenario-family layouts for training.

Layout j of the stream is built on base b = ``j // REUSE``: recipe ``b mod R`` (a family and
its parameters) generated with seed ``layout_seed(seed, b)``; then ``clutter`` random
obstacles are scattered over its free cells with seed ``layout_seed(seed, j, t)`` for the
first try t that keeps the goal reachable (see CLUTTER_TRIES). A base serves
REUSE layouts, each with its own clutter: generating a family layout costs far more than
scattering clutter, and the stream feeds a training run. So a training set that drew n layouts is
regenerated from (size, recipes, clutter, seed, n) alone, as training_set.json records it.
The clutter makes every training layout's obstacle set its own: the bare family layouts of a
test suite (a cul-de-sac on a 16x16 grid has few distinct placements) are never repeated.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from assure.errors import InputError
from assure.scenarios.family import ParamError, generate_grids
from assure.scenarios.floyd import chosen_sets, words_needed
from assure.scenarios.generate import layout_seed
from assure.scenarios.registry import get_family
from assure.scenarios.seeds import layout_seeds, seeded
from assure.world.batch import LayoutBatch
from assure.world.geometry import is_solvable

GENERATOR = "assure.scenarios.stream.FamilyStream"
"""The name training_set.json gives this generator."""
CLUTTER_TRIES = 8
"""Scatters tried per clutter level: the full clutter first, then half, then a quarter;
kept bare only if all fail (never seen for the recipes the curricula use)."""
LEVELS = (1.0, 0.5, 0.25)
REUSE = 4
"""Consecutive layouts built on one family layout (each with its own clutter)."""
PREFETCH = 64
"""Layouts built at once (a VecEnv takes a few per step; the solvability check is batched)."""


def expand_recipes(items: Sequence[Mapping[str, Any]], where: str) -> tuple[dict[str, Any], ...]:
    """``{family, params}`` items; a list-valued parameter expands to one recipe per value."""
    out = []
    for i, item in enumerate(items):
        if not isinstance(item, Mapping) or set(item) - {"family", "params"}:
            raise InputError(f"{where}[{i}]: give {{family: NAME, params: {{...}}}}")
        family = get_family(item.get("family"), f"{where}[{i}].family")
        params = dict(item.get("params") or {})
        keys = sorted(params)
        values = [v if isinstance(v, list) else [v] for v in (params[k] for k in keys)]
        for combo in itertools.product(*values):
            p = dict(zip(keys, combo, strict=True))
            try:
                family.resolve(p)
            except ParamError as exc:
                raise InputError(f"{where}[{i}].params.{exc.key}: {exc.text}") from None
            out.append({"family": family.name, "params": p})
    if not out:
        raise InputError(f"{where}: give at least one recipe")
    return tuple(out)


class FamilyStream:
    """Family layouts of one grid size with random clutter (see the module docstring)."""

    def __init__(
        self, size: Sequence[int], recipes: Sequence[Mapping[str, Any]], clutter: int, seed: int
    ) -> None:
        self.size = (int(size[0]), int(size[1]))
        self.recipes = tuple({"family": r["family"], "params": dict(r["params"])}
                             for r in recipes)
        self.clutter = int(clutter)
        self.seed = int(seed)
        self.n_drawn = 0
        """How many layouts have been taken so far (settable: a resumed run skips ahead)."""
        self._cache: LayoutBatch | None = None
        self._cache_at = 0
        for r in self.recipes:  # fail now, naming the recipe, not mid-training
            get_family(r["family"]).check(self.size, get_family(r["family"]).resolve(r["params"]))

    def base(self, b: int, seed: int | None = None
             ) -> tuple[np.ndarray, tuple[int, int], tuple[int, int]]:
        """Family layout b as (blocked grid, start, goal); ``seed``: its layout seed, if known."""
        recipe = self.recipes[b % len(self.recipes)]
        seed = layout_seed(self.seed, b) if seed is None else seed
        return get_family(recipe["family"]).generate_grid(self.size, recipe["params"], seed)

    def skip(self, n: int) -> None:
        """Move past the next ``n`` layouts (each is built from its index alone)."""
        self.n_drawn += n

    def take(self, n: int) -> LayoutBatch:
        """The next ``n`` layouts, labelled ``"<seed>:f<index>"``."""
        first = self.n_drawn
        if self._cache is None or not (self._cache_at <= first
                                       and first + n <= self._cache_at + len(self._cache)):
            self._cache, self._cache_at = self.build(first, max(n, PREFETCH)), first
        lo = first - self._cache_at
        self.n_drawn += n
        return self._cache.subset(slice(lo, lo + n))

    def build(self, first: int, n: int) -> LayoutBatch:
        """Layouts ``first .. first + n - 1`` of the stream."""
        js = np.arange(first, first + n)
        numbers = np.unique(js // REUSE)
        jobs = [(get_family(self.recipes[b % len(self.recipes)]["family"]),
                 self.recipes[b % len(self.recipes)]["params"], seed)
                for b, seed in zip(numbers.tolist(), layout_seeds(self.seed, numbers).tolist(),
                                   strict=True)]
        bases = dict(zip(numbers.tolist(), generate_grids(jobs, self.size), strict=True))
        bare = np.stack([bases[j // REUSE][0] for j in js])
        start = np.array([bases[j // REUSE][1] for j in js], dtype=np.int64).reshape(n, 2)
        goal = np.array([bases[j // REUSE][2] for j in js], dtype=np.int64).reshape(n, 2)
        return LayoutBatch(self._clutter(bare, start, goal, js), start, goal,
                           tuple(f"{self.seed}:f{j}" for j in js))

    def _clutter(self, bare: np.ndarray, start: np.ndarray, goal: np.ndarray,
                 js: np.ndarray) -> np.ndarray:
        """Each grid with its first solvable scatter of clutter (tries checked in batches of
        at most CLUTTER_ROWS grids: every grid's tries are its own)."""
        return np.concatenate([
            self._clutter_rows(bare[lo:lo + CLUTTER_ROWS], start[lo:lo + CLUTTER_ROWS],
                               goal[lo:lo + CLUTTER_ROWS], js[lo:lo + CLUTTER_ROWS])
            for lo in range(0, len(js), CLUTTER_ROWS)]) if len(js) else bare.copy()

    def _clutter_rows(self, bare: np.ndarray, start: np.ndarray, goal: np.ndarray,
                      js: np.ndarray) -> np.ndarray:
        out, todo = bare.copy(), np.arange(len(js))
        tries = [(t, level) for level in LEVELS for t in range(CLUTTER_TRIES)]
        free = FreeCells(bare, start, goal)  # a grid's free cells are the same at every try
        for t, (_, level) in enumerate(tries):
            k = int(round(self.clutter * level))
            if todo.size == 0 or k == 0:
                break
            tried = free.scatter(todo, layout_seeds(self.seed, js[todo], t + 1), k)
            ok = is_solvable(tried, start[todo], goal[todo])
            out[todo[ok]] = tried[ok]
            todo = todo[~ok]
        return out

    def describe(self) -> dict[str, Any]:
        """What training_set.json records to regenerate the stream (n_layouts aside)."""
        return {"generator": GENERATOR, "recipes": [dict(r) for r in self.recipes],
                "clutter": self.clutter}


CLUTTER_ROWS = 4096
"""Grids whose clutter is drawn together (bounds the free-cell table's memory)."""


class FreeCells:
    """The free cells of a stack of bare grids (start and goal excluded), ascending, and
    scatters of clutter over them: ``rng.choice(free, size=min(k, free.size),
    replace=False)`` blocked, with ``rng = default_rng(seed)`` per grid and try, drawn for
    all the grids at once (assure.scenarios.floyd)."""

    def __init__(self, bare: np.ndarray, start: np.ndarray, goal: np.ndarray) -> None:
        n, _, h = bare.shape
        self.bare = bare
        self.free = ~bare.reshape(n, -1)
        rows = np.arange(n)
        self.free[rows, start[:, 0] * h + start[:, 1]] = False
        self.free[rows, goal[:, 0] * h + goal[:, 1]] = False
        self.count = self.free.sum(axis=1)
        self.rank = np.cumsum(self.free, axis=1, dtype=np.int32) - 1
        """Per cell, its place among its grid's free cells (where it is free)."""

    def of(self, i: int) -> np.ndarray:
        return np.flatnonzero(self.free[i])

    def scatter(self, todo: np.ndarray, seeds: np.ndarray, k: int) -> np.ndarray:
        """Grids ``todo`` with ``k`` (or all, if fewer) of their free cells blocked."""
        tried = self.bare[todo].copy()
        flat = tried.reshape(len(todo), -1)
        pops = self.count[todo]
        every = pops <= k  # fewer free cells than clutter: all of them, whatever the draws
        flat[every] |= self.free[todo[every]]
        some = np.flatnonzero(~every)
        if some.size:
            words = words_needed(k)
            raw = np.stack([gen.bit_generator.random_raw(words) for gen in seeded(seeds[some])])
            mask, exact = chosen_sets(raw, pops[some], k)
            place = np.clip(self.rank[todo[some]], 0, mask.shape[1] - 1)
            flat[some] |= np.take_along_axis(mask, place, axis=1) & self.free[todo[some]]
            for r in some[~exact]:  # a draw numpy would take again: numpy's own answer
                flat[r] = self.bare[todo[r]].ravel()
                gen = np.random.default_rng(int(seeds[r]))
                flat[r, gen.choice(self.of(todo[r]), size=k, replace=False)] = True
        return tried
