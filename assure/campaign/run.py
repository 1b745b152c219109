"""``run_campaign``: evaluate, check, and write report.html, evidence.json, junit.xml."""

from __future__ import annotations

import hashlib
import json
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from assure.campaign import analyses, falsification, provenance
from assure.campaign.aggregate import collect_runs
from assure.campaign.config import CampaignConfig, load_campaign
from assure.campaign.context import CampaignContext
from assure.campaign.early_stop import evaluate
from assure.campaign.equivalence import deployment_equivalence
from assure.campaign.plan import declared_candidates, plan_units, with_candidates
from assure.campaign.preflight import OUTPUTS, preflight
from assure.campaign.rare_events import rare_events
from assure.campaign.rewrite import save_results
from assure.campaign.safety_case import write_safety_case
from assure.campaign.store import ResultStore
from assure.campaign.streams import Stream, on_stream, stream_record
from assure.campaign.suites import prepare_suites
from assure.campaign.training_logs import training_logs
from assure.campaign.units import execute
from assure.environment import environment, environment_fingerprint
from assure.errors import InputError
from assure.fingerprint import code_fingerprint
from assure.outputs import CreatedGuard
from assure.results.campaign_results import CampaignResults
from assure.results.records import RunKind
from assure.safety import signing
from assure.safety.evidence import CampaignEvidence

Progress = Callable[[str, int, int], None]
"""Called with (phase, done, total): 0 done when a phase starts, ``total`` when it ends
(evaluation counts work units, the other phases 0 then 1 of 1)."""


@dataclass(frozen=True)
class CampaignOutcome:
    """What a campaign run produced."""

    out_dir: Path
    """Folder holding report.html, evidence.json, junit.xml, results.json, campaign.sqlite."""
    results: dict[str, Any]
    """The results contract (results.json)."""
    evidence: CampaignEvidence
    """Every candidate's requirement verdicts (evidence.json)."""
    notes: list[str] = field(default_factory=list)
    """What was skipped and why."""
    n_units_run: int = 0
    """Work units evaluated by this run (the rest came from the store)."""


def run_campaign(
    config_path: str | Path,
    *,
    quick: bool = False,
    out: str | Path | None = None,
    backend: str | None = None,
    workers: int | None = None,
    progress: Progress | None = None,
    candidates: list[str] | None = None,
    baseline: str | Path | None = None,
    stream: Stream | str = Stream.RELEASE,
) -> CampaignOutcome:
    """Run (or resume) a campaign; ``candidates`` (``DIR[@SHIELD]``) replace the config's;
    ``baseline``: the released model's evidence folder, for the report's release diff;
    ``stream``: release (the evidence) or development (for choosing: assure.campaign.streams)."""
    config_path = Path(config_path)
    stream = Stream(stream)
    written = load_campaign(config_path)
    cfg = on_stream(written, stream)
    root = (config_path.parent / cfg.root).resolve()
    declared = declared_candidates(cfg, candidates)
    cfg = with_candidates(cfg, root, declared)
    out_dir = Path(out) if out is not None else root / cfg.output
    preflight(cfg, root, out_dir, backend, workers, config_path)
    # A run refused after this point (a bad suite file, say) removes what it created.
    with _guard(out_dir):
        store = ResultStore(out_dir / "campaign.sqlite", signing.store_secret())
        try:
            if not store.check_config(_fingerprint(cfg, quick), _origin(cfg)):
                raise InputError(
                    f"{out_dir}: holds results of another campaign (or of a quick run), "
                    "which stay valid and resumable: choose another output folder"
                )
            ctx = CampaignContext(cfg, config_path, root, out_dir, store, quick,
                                  tuple(declared), stream_record(written, stream))
            return _run(ctx, backend, workers, progress, baseline)
        finally:
            store.close()


def _run(
    ctx: CampaignContext, backend: str | None, workers: int | None, progress: Progress | None,
    baseline: str | Path | None = None,
) -> CampaignOutcome:
    with _phase(progress, "suites"):
        suites = prepare_suites(ctx)
        units, plan_notes = plan_units(ctx.cfg, ctx.root, suites.prepared, ctx.quick)
    flown = evaluate(ctx, units, backend, workers, progress, execute)
    n_run = flown.n_run
    plan_notes = [*plan_notes, *flown.notes, *_store_notes(ctx.store)]
    records = collect_runs(flown.used, ctx.store, suites.tags, flown.stops)
    with _phase(progress, "coverage"):
        cover = analyses.coverage(ctx, suites.prepared)
    searches = falsification.start(ctx)  # in processes of their own, beside distinctness
    try:
        with _phase(progress, "distinctness"):
            distinct = analyses.distinctness(ctx, suites.prepared)
        with _phase(progress, "falsification"):
            falsify = searches.finish()
    finally:
        searches.stop()
    with _phase(progress, "rare events"):
        rare = rare_events(ctx)
    notes = (*plan_notes, *cover.notes, *distinct.notes, *falsify.notes, *rare.notes)
    candidates = list(ctx.candidates)
    with _phase(progress, "equivalence"):
        equivalence = deployment_equivalence(ctx, candidates)
    typed = CampaignResults(
        campaign=ctx.cfg.name, quick=ctx.quick,
        runs=tuple(r for r in records if r.kind is not RunKind.FAULT),
        faults=tuple(r for r in records if r.kind is RunKind.FAULT),
        notes=notes, coverage=cover.value, distinctness=distinct.value,
        falsification=falsify.value, training=training_logs(ctx),
        inputs=provenance.input_hashes(ctx, suites.prepared),
        code_version=provenance.code_version(),
        candidates=tuple(c.to_dict() for c in candidates), code_fingerprint=code_fingerprint(),
        sources=provenance.sources(ctx),
        comparisons=ctx.cfg.comparisons.model_dump(mode="json"),
        equivalence=equivalence, stream=ctx.stream, environment=environment(),
        rare_events=rare.value,
    )
    results = save_results(ctx, typed)
    with _phase(progress, "safety case"):
        evidence = write_safety_case(ctx, results, candidates, baseline)
    return CampaignOutcome(ctx.out_dir, results, evidence, list(notes), n_run)


@contextmanager
def _phase(progress: Progress | None, name: str) -> Iterator[None]:
    """Tell ``progress`` a phase began (0 of 1) and ended (1 of 1)."""
    if progress is not None:
        progress(name, 0, 1)
    yield
    if progress is not None:
        progress(name, 1, 1)


def _guard(out_dir: Path) -> CreatedGuard:
    if not out_dir.exists():
        return CreatedGuard(out_dir)
    return CreatedGuard(*(out_dir / name for name in OUTPUTS))


def _origin(cfg: CampaignConfig) -> dict[str, str]:
    """What made a store's units: the whole config, the code and the environment."""
    text = json.dumps(cfg.model_dump(mode="json"), sort_keys=True, default=str)
    return {"config": hashlib.sha256(text.encode()).hexdigest(), "code": code_fingerprint(),
            "environment": environment_fingerprint()}


def _store_notes(store: ResultStore) -> list[str]:
    notes = []
    if store.origin_changed:
        notes.append("store: made with another config, code or environment; the units that "
                     "changed were re-run")
    if store.n_rejected:
        notes.append(f"store: {store.n_rejected} stored unit(s) failed their integrity check "
                     "and were re-run")
    return notes


def _fingerprint(cfg: CampaignConfig, quick: bool) -> str:
    """Which campaign a store belongs to: its name and mode. Not the whole config: units are
    keyed by content, so an edited config resumes and re-runs only what the edit changed."""
    text = json.dumps({"campaign": cfg.name, "quick": quick}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()
