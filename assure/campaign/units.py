"""Work units: the campaign's grain of evaluation, resume and parallel execution.

A unit is a contiguous range of episodes of one run (navigator x suite x shield x fault).
Its key hashes everything that fixes its result (the navigator's manifest and the layouts'
content, not where files lie). Its random draws do not derive from that key: episode ``i``
of a run draws from (campaign seed, the run's layouts and fault, ``i``) alone
(:mod:`assure.world.streams`), so the way a run is cut into units, the number of workers
and the navigator flown change no episode's draws. The store keys a unit by its key and
the code fingerprint: a change to either re-runs it.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from assure.evaluation.build import build_navigator
from assure.evaluation.runner import evaluate_layouts, run_batch
from assure.results.conditions import MoveMode, RunConditions
from assure.results.layout_source import LayoutSource, RandomLayouts, content_key
from assure.shield.faults import FaultSet, parse_faults
from assure.shield.risk_declaration import risk_options
from assure.world.streams import STREAM_VERSION, run_seed


@dataclass(frozen=True)
class Unit:
    """Episodes ``start..stop`` of one run."""

    navigator: str
    """As the config names it (a baseline or a policy folder relative to the root)."""
    navigator_path: str
    """Where to load it from (not part of the key: results do not depend on it)."""
    navigator_sha256: str
    """sha256 of the policy's manifest.json ('' for baselines): a retrained policy is new."""
    shield: str
    fault: str
    """``none`` or a fault spec such as ``wind=0.1``."""
    suite: str
    """Run's suite name: ``paper-<size>-<k>``, a suite's name, or ``fault-<size>-<k>``."""
    source: LayoutSource
    """Where layouts come from: random (size, k, seed, n) or a file (path, sha256)."""
    start: int
    stop: int
    deterministic: bool
    max_steps: int
    risk: str = ""
    """The risk part's declared model (assure.shield.risk_declaration), '' without it."""
    kind: str = "suite"
    """The run's RunKind (paper, suite, fault): how it is reported, not what it computes."""
    campaign_seed: int = 0
    """The campaign's seed (its stream's): with the layouts and the fault, it fixes every
    episode's random draws."""
    code: str = ""
    """Fingerprint of the code that computes it (assure.fingerprint): part of the store key,
    not of the seed, so new code re-runs a unit with the same random draws."""
    environment: str = ""
    """Fingerprint of the interpreter and dependencies (assure.environment): part of the
    store key like ``code``, so a store made in another environment is re-run, not reused."""
    faults: FaultSet | None = field(default=None, compare=False, repr=False)
    """``fault`` parsed: the plan parses each spec once per campaign and every unit of it
    carries the models to its worker (None for ``none``). Not part of the key or the spec:
    ``fault`` is."""

    monitored: bool = field(default=False, compare=False, repr=False)
    """A unit of a run the campaign monitors for early stop (assure.campaign.early_stop):
    set by the gate's re-plan, which checks results.json records the stop's monitoring.
    Not part of the key or the spec."""

    def __post_init__(self) -> None:
        if self.faults is None and self.fault != "none":  # a unit made outside the plan
            object.__setattr__(self, "faults", parse_faults(self.fault))

    @property
    def run_key(self) -> tuple[str, str, str, str, bool]:
        return (self.navigator, self.suite, self.shield, self.fault, self.deterministic)

    def spec(self) -> dict[str, Any]:
        out = {f.name: getattr(self, f.name) for f in fields(self)
               if f.name not in ("faults", "monitored")}
        out["source"] = self.source.to_dict()
        return out

    @property
    def key(self) -> str:
        """Hash of what fixes the result: where files lie is left out, their content is not."""
        spec = self.spec()
        del spec["navigator_path"], spec["kind"], spec["code"], spec["environment"]
        if not spec["risk"]:  # keys (and seeds) of units without the risk part stay as they were
            del spec["risk"]
        spec["source"] = content_key(self.source)
        text = json.dumps(spec, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()

    @property
    def store_key(self) -> str:
        """Key of the stored result: the content key, the code and the environment."""
        text = f"{self.key}:{self.code}:{self.environment}"
        return hashlib.sha256(text.encode()).hexdigest()

    @property
    def conditions(self) -> RunConditions:
        """What the run flew under, besides its navigator and layouts (the run record's)."""
        return RunConditions(self.max_steps, MoveMode.of(self.deterministic), STREAM_VERSION,
                             self.fault, self.shield, self.risk)

    @property
    def episode_seed(self) -> int:
        """Seed of the run's episode streams: campaign seed, layouts' content and fault.

        Not the navigator, shield or move mode: every navigator flown on these layouts
        meets the same fault draws (common random numbers), which is what pairs its
        episodes with another's. Not ``start``/``stop``: chunking changes nothing.
        """
        return run_seed(self.campaign_seed, sorted(content_key(self.source).items()),
                        self.fault)


def split(
    template: dict[str, Any], n: int, chunk: int
) -> list[Unit]:
    """Units covering episodes 0..n of one run, ``chunk`` episodes each."""
    return [Unit(start=i, stop=min(i + chunk, n), **template) for i in range(0, n, chunk)]


def execute(unit: Unit) -> dict[str, np.ndarray]:
    """Evaluate one unit; a pure function of the unit (safe in any process)."""
    navigator = build_navigator(unit.navigator_path, unit.shield, risk_options(unit.risk),
                                reuse=True)
    kw = {"deterministic": unit.deterministic, "max_steps": unit.max_steps,
          "disturbance": unit.faults}
    src = unit.source
    if isinstance(src, RandomLayouts):
        index = np.arange(unit.start, unit.stop)
        batch = src.batch(unit.stop).subset(slice(unit.start, unit.stop))
        return run_batch(navigator, batch, seed=unit.episode_seed, index=index, **kw)
    layouts = src.layouts()[unit.start : unit.stop]
    return evaluate_layouts(navigator, layouts, seed=unit.episode_seed, first=unit.start,
                            **kw).columns
