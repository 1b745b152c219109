"""The campaign's analyses besides evaluation: coverage and distinctness (falsification:
assure.campaign.falsification)."""

from __future__ import annotations

import multiprocessing
from concurrent.futures import ProcessPoolExecutor
from typing import Any

from assure.campaign.context import CampaignContext, Found
from assure.campaign.plan import PreparedSuite
from assure.campaign.suites import evaluated_layouts
from assure.fileio import input_name
from assure.navigators.manifest import is_policy_folder
from assure.navigators.registry import BASELINES
from assure.results.distinctness import DEVELOPMENT_KEY
from assure.world.suite import load_suite


def coverage(ctx: CampaignContext, suites: list[PreparedSuite]) -> Found:
    """Which declared edge-case bins the suites fill (None without a coverage suite)."""
    if ctx.cfg.coverage_suite is None or not suites:
        return Found(None)
    from assure.scenarios import coverage_report

    spec = ctx.root / ctx.cfg.coverage_suite

    def compute() -> dict[str, Any]:
        layouts = [lay for s in suites for lay in load_suite(s.path)]
        return coverage_report(layouts, spec).to_dict()

    return Found(ctx.cached("coverage", [_sha(spec), [s.sha256 for s in suites]], compute))


def distinctness(ctx: CampaignContext, suites: list[PreparedSuite]) -> Found:
    """Each training set against every evaluated layout, keyed by the spec's path.

    The training sets are those of every evaluated policy (its folder's training_set.json,
    so every candidate's) and any the config lists besides.
    """
    from assure.distinct.spec import SPEC_NAME, check_bound

    root, names = ctx.root, training_specs(ctx)
    specs = [root / p for p in names if (root / p).is_file()]
    for spec in specs:  # a policy's own set must be the one it was trained on (even cached)
        if spec.name == SPEC_NAME and is_policy_folder(spec.parent):
            check_bound(spec.parent)
    notes = tuple(f"distinctness: no training-set spec at {p}; skipped"
                  for p in names if not (root / p).is_file())
    from assure.distinct import check_distinct, index_tests
    from assure.distinct.check import DistinctOptions
    from assure.safety import distinct_thresholds, load_requirements

    thresholds = distinct_thresholds(load_requirements(ctx.requirements_path))
    streams = _streams_apart(ctx, thresholds)
    if not specs:
        return Found(streams, notes)
    limit = ctx.cfg.quick.distinct_train_limit if ctx.quick else None
    indexed: list = []  # the test side, indexed once for every spec (and only if one runs)

    # The training side's lessons split over the campaign's worker processes (the same
    # report for any number: assure.distinct.check); phases run one after another, so the
    # workers are idle here.
    options = DistinctOptions(workers=ctx.cfg.workers)

    def one(spec) -> dict[str, Any]:
        if not indexed:
            indexed.append(index_tests(evaluated_layouts(ctx, suites), thresholds, options))
        found = check_distinct(spec, indexed[0], thresholds, limit=limit,
                               options=options).to_dict()
        # Named relative to the root (the evidence must not depend on where it was made);
        # a candidate's folder outside the root is named as given.
        return {**found, "train_source": input_name(spec, root)}

    tested = [_evaluated_inputs(ctx), [s.sha256 for s in suites], repr(thresholds), limit]
    reports = {input_name(spec, root):
               ctx.cached("distinctness", [_sha(spec), *tested], lambda s=spec: one(s))
               for spec in specs}
    return Found({**reports, **(streams or {})}, notes)


def _streams_apart(ctx: CampaignContext, thresholds: Any) -> dict[str, Any] | None:
    """On the release stream: its random layouts against the development stream's, one
    configuration at a time (layouts of other sizes cannot repeat each other), as a test
    set against a training set: what chose the candidate must not be its evidence."""
    if not ctx.on_release_stream:
        return None
    inputs = [ctx.cfg.seed, ctx.cfg.development_seed, _evaluated_inputs(ctx),
              repr(thresholds)]
    found = ctx.cached("distinctness-streams", inputs, lambda: _stream_report(ctx, thresholds))
    return None if found is None else {DEVELOPMENT_KEY: found}


def _stream_report(ctx: CampaignContext, thresholds: Any) -> dict[str, Any] | None:
    from assure.campaign.suites import random_batches

    dev = ctx.cfg.model_copy(update={"seed": ctx.cfg.development_seed})
    pairs = [(name, theirs, mine, thresholds) for (name, mine), (_, theirs)
             in zip(random_batches(ctx.cfg, ctx.quick), random_batches(dev, ctx.quick),
                    strict=True)]
    if not pairs:
        return None
    workers = min(ctx.cfg.workers, len(pairs))
    if workers > 1:  # one check per configuration, independent: side by side
        fork = multiprocessing.get_context("fork")  # the batches are inherited, not sent
        with ProcessPoolExecutor(workers, mp_context=fork) as pool:
            parts = dict(pool.map(_stream_part, pairs))
    else:
        parts = dict(map(_stream_part, pairs))
    return {"passed": all(p["passed"] for p in parts.values()),
            "verdict": "distinct" if all(p["passed"] for p in parts.values()) else "not distinct",
            "train_source": f"development stream (seed {dev.seed})",
            "n_test": sum(p["n_test"] for p in parts.values()),
            "configurations": parts}


def _stream_part(pair: tuple[str, Any, Any, Any]) -> tuple[str, dict[str, Any]]:
    """One configuration's release layouts against its development ones (top level: a
    worker process runs it)."""
    from assure.distinct import check_distinct

    name, theirs, mine, thresholds = pair
    return name, check_distinct(theirs, mine, thresholds).to_dict()


def training_specs(ctx: CampaignContext) -> list[str]:
    """Training-set specs to check: each evaluated policy's, then the config's extra ones."""
    from assure.distinct.spec import SPEC_NAME

    own = [f"{e.name.rstrip('/')}/{SPEC_NAME}" for e in ctx.cfg.navigators
           if e.name not in BASELINES and is_policy_folder(ctx.root / e.name)]
    return list(dict.fromkeys(own + list(ctx.cfg.distinctness_train)))


def _evaluated_inputs(ctx: CampaignContext) -> list:
    """What fixes the random layouts the campaign evaluates (paper and fault study)."""
    from assure.campaign.plan import fault_layouts, paper_configs

    faults = [part.source for part in fault_layouts(ctx.cfg, ctx.quick)] or None
    return [ctx.cfg.seed, paper_configs(ctx.cfg, ctx.quick), faults]


def _sha(path) -> str:
    from assure.fileio import sha256_file

    return sha256_file(path)
