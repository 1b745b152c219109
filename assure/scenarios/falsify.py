"""Falsification: search for layouts on which a navigator fails, then shrink them.

A population of solvable layouts (random clutter plus the edge-case families) is
evaluated in one batch; parents are picked by tournament on robustness (lower = nearer
to failing, see :mod:`assure.scenarios.judge`) and mutated (add, remove or move an
obstacle; move the start or the goal). Every failure found is shrunk
(:mod:`assure.scenarios.shrink`) to a minimal counterexample, re-checked, and kept once
per distinct content.

**The budget is a number of evaluated episodes**, so a navigator, config and seed give the
same counterexamples on any machine and backend, loaded or not. Episodes rather than
generations because every evaluator call costs them, the shrinking and re-checks as much as
the mutation search (which often runs no generation at all when the first population
already fails), and they are what a run reports. An evaluator call that would go past the
budget is not made: the search ends there, with at most ``budget_episodes`` episodes.
A wall-clock cap (``budget_s``) may remain as a guard; a run it stops is recorded as
incomplete (``complete: false``, ``stopped_by: "time"``), since another machine would
have gone on and found other counterexamples.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from assure import limits
from assure.errors import InputError
from assure.navigators.base import Navigator
from assure.scenarios.family import ParamError
from assure.scenarios.judge import Judge
from assure.scenarios.mutation import mutate, random_layout, solvable_mask
from assure.scenarios.registry import FAMILIES
from assure.scenarios.shrink import ShrinkPool
from assure.world.actions import DEFAULT_MAX_STEPS
from assure.world.layout import Layout

MAX_BUDGET_EPISODES = 10_000_000
"""Largest episode budget accepted (a typo guard: days of work on this machine)."""
MAX_BUDGET_S = limits.MAX_BUDGET_S
"""Largest wall-clock guard accepted: a week (assure.limits)."""

SEED_FAMILIES = ("cul-de-sac", "wall-gap", "pocket", "corridor", "spiral", "maze", "dense-clutter")
"""Families whose default layouts seed the first population (where they fit the size)."""


@dataclass(frozen=True)
class FalsifyOptions:
    """How the search runs."""

    population: int = 64
    """Layouts per generation."""
    deterministic: bool = True
    """Evaluate the navigator's most probable move (False: sample its distribution)."""
    repeats: int = 1
    """Rollouts per layout (use more for stochastic navigators)."""
    fail_share: float = 0.5
    """Share of rollouts that must fail for a layout to count as failing."""
    max_steps: int = DEFAULT_MAX_STEPS
    """Step limit of every rollout (a timeout is a failure)."""
    density: tuple[float, float] = (0.05, 0.3)
    """Obstacle density range of the random layouts."""
    square: bool = True
    """Keep shrunk grids square (the paper's grids are)."""
    shrink_batch: int = 24
    """Failures shrunk at once (their candidates share the evaluator calls)."""
    sizes_per_round: int | None = 2
    """Grid sizes judged per shrink round (each costs one step loop; None: all)."""
    max_counterexamples: int | None = None
    """Stop early once this many distinct minimal counterexamples are found."""


@dataclass(frozen=True)
class FalsificationResult:
    """What a falsification run found."""

    navigator: str
    """The navigator's name."""
    size: int
    """Grid side searched."""
    budget_episodes: int | None
    """Episode budget given (None: the run was bounded by ``budget_s`` alone)."""
    budget_s: float | None
    """Wall-clock guard given (None: no guard)."""
    stopped_by: str
    """Why the search ended: ``episodes``, ``counterexamples`` or ``time``."""
    seed: int
    """Seed of the search."""
    elapsed_s: float
    """Wall-clock time used."""
    episodes: int
    """Episodes run (search, shrinking and re-checks)."""
    generations: int
    """Mutation rounds completed."""
    n_failures: int
    """Distinct failing layouts met before shrinking."""
    counterexamples: list[Layout] = field(default_factory=list)
    """Distinct minimal counterexamples, tagged with navigator, outcome and how found."""
    options: FalsifyOptions = field(default_factory=FalsifyOptions)
    """The options of the run."""

    @property
    def complete(self) -> bool:
        """Whether the result is the one the seed determines (the wall clock did not stop it)."""
        return self.stopped_by != "time"

    @property
    def smallest(self) -> Layout | None:
        """The counterexample with the fewest cells, then fewest obstacles."""
        if not self.counterexamples:
            return None
        return min(self.counterexamples,
                   key=lambda c: (c.size[0] * c.size[1], len(c.obstacles), c.content_hash))

    def to_dict(self) -> dict[str, Any]:
        small = self.smallest
        return {
            "navigator": self.navigator,
            "size": self.size,
            "budget_episodes": self.budget_episodes,
            "budget_s": self.budget_s,
            "complete": self.complete,
            "stopped_by": self.stopped_by,
            "seed": self.seed,
            "elapsed_s": round(self.elapsed_s, 3),
            "episodes": self.episodes,
            "generations": self.generations,
            "n_failures": self.n_failures,
            "n_counterexamples": len(self.counterexamples),
            "deterministic": self.options.deterministic,
            "repeats": self.options.repeats,
            "max_steps": self.options.max_steps,
            "smallest": None if small is None else small.to_dict(),
            "counterexamples": [c.to_dict() for c in self.counterexamples],
        }


def falsify(
    navigator: Navigator,
    size: int,
    budget_s: float | None = None,
    seed: int = 0,
    options: FalsifyOptions | None = None,
    *,
    budget_episodes: int | None = None,
) -> FalsificationResult:
    """Search ``size`` x ``size`` layouts for ``budget_episodes`` evaluated episodes (at most
    ``budget_s`` seconds if given); the minimal failures found."""
    opts = options or FalsifyOptions()
    check_request(size, budget_s, budget_episodes, opts)
    t0 = time.perf_counter()
    deadline = None if budget_s is None else t0 + budget_s
    search = _Search(navigator, size, seed, opts, _Budget(budget_episodes, deadline))
    search.run()
    return FalsificationResult(
        navigator=navigator.name, size=size, budget_episodes=budget_episodes,
        budget_s=budget_s, stopped_by=search.budget.stopped_by or "episodes", seed=seed,
        elapsed_s=time.perf_counter() - t0, episodes=search.judge.n_episodes,
        generations=search.generation, n_failures=len(search.seen_failures),
        counterexamples=list(search.minimal.values()), options=opts,
    )


def check_request(size: int, budget_s: float | None, budget_episodes: int | None,
                  opts: FalsifyOptions, names: Mapping[str, str] | None = None) -> None:
    """Raise :class:`InputError` on a request :func:`falsify` cannot run (before any work).

    ``names``: how the caller names ``size``, ``budget_s`` and ``budget_episodes`` in its
    messages (the command line: ``--size``, ``--budget``, ``--budget-episodes``); by default
    as the parameters, which are the campaign config's keys.
    """
    said = {k: k for k in ("size", "budget_s", "budget_episodes")} | dict(names or {})
    if not 3 <= size <= 256:
        raise InputError(f"{said['size']} {size}: must be between 3 and 256")
    if budget_s is None and budget_episodes is None:
        raise InputError(f"falsification needs {said['budget_episodes']} N (and may add "
                         f"{said['budget_s']} SECONDS as a wall-clock guard)")
    if budget_s is not None and not (isinstance(budget_s, float | int)
                                     and 0 < budget_s <= MAX_BUDGET_S):
        raise InputError(f"{said['budget_s']} {budget_s}: must be a positive number of "
                         f"seconds, at most {MAX_BUDGET_S:.0f}")
    if opts.population < 2:
        raise InputError(f"population {opts.population}: must be at least 2")
    if budget_episodes is not None:
        _check_episodes(budget_episodes, opts.population * opts.repeats,
                        said["budget_episodes"])
    lo, hi = opts.density
    if not 0.0 <= lo <= hi < 1.0:
        raise InputError(f"density {opts.density}: need 0 <= low <= high < 1")


def _check_episodes(budget: int, first: int, name: str) -> None:
    """The budget must pay for the first population, or the search would evaluate nothing."""
    if isinstance(budget, bool) or not isinstance(budget, int):
        raise InputError(f"{name} {budget!r}: must be a whole number of episodes")
    if not first <= budget <= MAX_BUDGET_EPISODES:
        raise InputError(f"{name} {budget}: must be between {first} (one "
                         f"population of layouts x rollouts) and {MAX_BUDGET_EPISODES}")


class _Budget:
    """Decides whether the next evaluator call may run, and remembers why the search ended."""

    def __init__(self, episodes: int | None, deadline: float | None) -> None:
        self.episodes, self.deadline = episodes, deadline
        self.stopped_by: str | None = None

    def affords(self, judge: Judge, n_layouts: int, enough: bool) -> bool:
        """Whether a call judging ``n_layouts`` fits; the episode count is checked before the
        clock, so where both would stop the run the deterministic reason is the one kept."""
        if self.stopped_by is None:
            self.stopped_by = self._reason(judge, n_layouts, enough)
        return self.stopped_by is None

    def _reason(self, judge: Judge, n_layouts: int, enough: bool) -> str | None:
        if enough:
            return "counterexamples"
        after = judge.n_episodes + n_layouts * judge.repeats
        if self.episodes is not None and after > self.episodes:
            return "episodes"
        # Guard: would another call as long as the last one end past the deadline?
        if self.deadline is not None and time.perf_counter() + judge.last_s >= self.deadline:
            return "time"
        return None


class _Search:
    """The state of one falsification run."""

    def __init__(self, nav: Navigator, size: int, seed: int, opts: FalsifyOptions,
                 budget: _Budget) -> None:
        self.nav, self.size, self.opts, self.budget = nav, size, opts, budget
        self.rng = np.random.default_rng([seed, 9])
        self.judge = Judge(nav, deterministic=opts.deterministic, repeats=opts.repeats,
                           fail_share=opts.fail_share, max_steps=opts.max_steps, seed=seed)
        self.origin: dict[str, str] = {}
        self.seen_failures: dict[str, Layout] = {}
        self.found_at: dict[str, int] = {}
        self.queue: list[Layout] = []
        self.minimal: dict[str, Layout] = {}
        self.pool = ShrinkPool(opts.square)
        self.generation = 0

    def affords(self, layouts: list[Layout]) -> bool:
        """Whether the budget pays for judging ``layouts`` (once no, the search is over)."""
        return self.budget.affords(self.judge, len(layouts), self._enough())

    def _enough(self) -> bool:
        cap = self.opts.max_counterexamples
        return cap is not None and len(self.minimal) >= cap

    def run(self) -> None:
        pop = self._initial()
        if not self.affords(pop):
            return
        robust = self._judge(pop)
        pop, robust = _survivors(pop, robust, self.opts.population)
        while self.budget.stopped_by is None:
            if self.queue:  # failures in hand: shrink them before searching for more
                self._shrink_stream()
                continue
            children = self._children(pop, robust)
            if not self.affords(children):
                return
            child_robust = self._judge(children)
            pop, robust = _survivors(pop + children, np.concatenate([robust, child_robust]),
                                     self.opts.population)
            self.generation += 1

    def _judge(self, layouts: list[Layout]) -> np.ndarray:
        """Robustness per layout (failing ones set to +inf, so they leave the population)."""
        if not layouts:
            return np.zeros(0)
        v = self.judge(layouts)
        for lay, failed in zip(layouts, v.fails, strict=True):
            if failed and lay.content_hash not in self.seen_failures:
                self.seen_failures[lay.content_hash] = lay
                self.found_at[lay.content_hash] = self.generation
                self.queue.append(lay)
        return np.where(v.fails | np.isnan(v.robustness), np.inf, v.robustness)

    def _shrink_stream(self) -> None:
        """Shrink queued failures, up to ``shrink_batch`` at a time, topping up as shrinks
        end; each round judges the running shrinks' candidates (at the busiest grid sizes)
        together with the finished counterexamples awaiting their re-check. Shrinks still
        running when the budget ends are dropped: only minimal counterexamples are reported."""
        pool, confirm = self.pool, []
        while self.queue or pool.active or confirm:
            while self.queue and len(pool.active) < self.opts.shrink_batch:
                src = self.queue.pop(0)
                pool.add(src.content_hash, src)
            confirm += pool.take_finished()
            per_round = self.opts.sizes_per_round
            cands = pool.candidates(pool.busiest_sizes(per_round) if per_round else None)
            batch = cands + [lay for _, lay in confirm]
            if not self.affords(batch):
                return
            v = self.judge(batch)
            pool.feed(v.fails[: len(cands)])
            self._accept(confirm, v.fails[len(cands) :], v.outcome[len(cands) :])
            confirm = pool.take_finished()
        if confirm and self.affords([lay for _, lay in confirm]):  # ended in the last round
            v = self.judge([lay for _, lay in confirm])
            self._accept(confirm, v.fails, v.outcome)

    def _accept(self, done: list[tuple[str, Layout]], fails: np.ndarray,
                outcomes: tuple[str, ...]) -> None:
        """Keep re-checked counterexamples that still fail, once per content."""
        for (key, lay), failed, outcome in zip(done, fails, outcomes, strict=True):
            if failed and lay.content_hash not in self.minimal:
                self.minimal[lay.content_hash] = self._tagged(lay, self.seen_failures[key], outcome)

    def _initial(self) -> list[Layout]:
        n = self.opts.population
        fams = [f for f in SEED_FAMILIES if _fits(f, self.size)]
        out = []
        for i in range(n):
            if fams and i % 2:
                name = fams[(i // 2) % len(fams)]
                lay = FAMILIES[name].generate((self.size,) * 2, None, int(self.rng.integers(2**31)))
                self.origin[lay.content_hash] = f"family:{name}"
            else:
                lay = self._random()
            out.append(lay)
        return out

    def _random(self) -> Layout:
        lay = random_layout(self.size, self.opts.density, self.rng)
        self.origin.setdefault(lay.content_hash, "random")
        return lay

    def _children(self, pop: list[Layout], robust: np.ndarray) -> list[Layout]:
        """Mutants of tournament winners, plus an eighth of fresh random layouts."""
        n, n_new = len(pop), max(1, self.opts.population // 8)
        fresh = [self._random() for _ in range(n_new)]
        if n == 0:
            return [f for f, ok in zip(fresh, solvable_mask(fresh), strict=True) if ok]
        a, b = self.rng.integers(n, size=(2, self.opts.population - n_new))
        parents = np.where(robust[a] <= robust[b], a, b)
        kids = [mutate(pop[p], self.rng, int(self.rng.integers(1, 4))) for p in parents]
        for p, kid in zip(parents, kids, strict=True):
            root = self.origin.get(pop[p].content_hash, "random").split(" ")[0]
            self.origin.setdefault(kid.content_hash, f"{root} mutation")
        cands = kids + fresh
        return [c for c, ok in zip(cands, solvable_mask(cands), strict=True) if ok]

    def _tagged(self, lay: Layout, src: Layout, outcome: str) -> Layout:
        how = self.origin.get(src.content_hash, "random").split(" ")
        tags = ["falsified", f"navigator={self.nav.name}", f"outcome={outcome}",
                f"found-by={'mutation' if len(how) > 1 else how[0]}", f"seeded-by={how[0]}",
                f"generation={self.found_at.get(src.content_hash, 0)}",
                f"shrunk-from={src.size[0]}x{src.size[1]}/{len(src.obstacles)}", "minimal"]
        return Layout(lay.size, lay.obstacles, lay.start, lay.goal,
                      f"cx-{lay.content_hash[:10]}", tuple(tags), None)


def _fits(name: str, size: int) -> bool:
    try:
        fam = FAMILIES[name]
        fam.check((size, size), fam.resolve(None))
    except ParamError:
        return False
    return True


def _survivors(pop: list[Layout], robust: np.ndarray, n: int) -> tuple[list[Layout], np.ndarray]:
    """The ``n`` least robust layouts, failing ones (inf) dropped; distinct contents."""
    order = np.argsort(robust, kind="stable")
    keep, seen = [], set()
    for i in order:
        h = pop[i].content_hash
        if np.isfinite(robust[i]) and h not in seen:
            seen.add(h)
            keep.append(int(i))
        if len(keep) == n:
            break
    return [pop[i] for i in keep], robust[keep]
