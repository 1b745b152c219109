"""The campaign's falsification phase: minimal counterexamples per navigator, searched in
processes of their own while the distinctness phase runs.

Each search is fixed by its seed and episode budget, so its result is the same however the
searches are scheduled. They used to run after distinctness, two at a time on two
workers: with three searches, the third ran alone and a core stood idle for half the phase.
:func:`start` now launches one process per missing search before the distinctness check,
and :meth:`Pending.finish` collects them after it, so their work fills the cores the check
leaves free. A process is started with "spawn" (it holds no torch of the parent's) and
reports through a pipe; the parent runs no thread of its own meanwhile, so the
distinctness check's "fork" workers inherit none. The wall-clock guard (``budget_s``)
still stops a search that runs long, and marks the phase incomplete in the notes; sharing
the cores stretches a search's wall time (the default campaign's take some 30 s alone,
against a guard of 240 s).
"""

from __future__ import annotations

import multiprocessing
from dataclasses import dataclass, field
from multiprocessing.connection import Connection
from typing import Any

from assure.campaign.context import CampaignContext, Found
from assure.campaign.plan import navigator_fields
from assure.errors import InputError
from assure.navigators.registry import navigator_source


@dataclass(frozen=True)
class _FalsifyJob:
    """One navigator's search: its store key and what a worker process needs to run it."""

    key: str
    name: str
    path: str
    shield: str
    size: int
    guard_s: float | None
    seed: int
    max_steps: int
    episodes: int


@dataclass
class Pending:
    """Searches under way (or found in the store); :meth:`finish` gives the phase's result."""

    ctx: CampaignContext
    jobs: list[_FalsifyJob]
    notes: list[str]
    found: dict[str, Any]
    running: list[tuple[_FalsifyJob, Any, Connection]] = field(default_factory=list)

    def finish(self) -> Found:
        """Wait for the searches, store their results and return the phase's finding."""
        if self.ctx.cfg.falsification is None:
            return Found(None)
        try:
            for job, process, conn in self.running:
                self.found[job.key] = _receive(job, process, conn)
                self.ctx.store.put_meta(job.key, self.found[job.key])
        finally:
            self.stop()
        runs = [self.found[job.key] for job in self.jobs]
        notes = self.notes + [
            f"falsification: the {r['budget_s']} s guard stopped the search of "
            f"{r['navigator']} before its episode budget; the phase is incomplete"
            for r in runs if not r.get("complete", True)]
        value = {"runs": runs, "counterexamples": [c for r in runs for c in r["counterexamples"]],
                 "complete": all(r.get("complete", True) for r in runs)}
        return Found(value, tuple(notes))

    def stop(self) -> None:
        """End every search still running (a campaign refused meanwhile leaves none behind)."""
        for _, process, conn in self.running:
            if process.is_alive():
                process.terminate()
            process.join()
            conn.close()
        self.running = []


def start(ctx: CampaignContext) -> Pending:
    """Launch the searches the store does not hold yet (inline with a single worker)."""
    study = ctx.cfg.falsification
    if study is None:
        return Pending(ctx, [], [], {})
    quick = ctx.cfg.quick
    budget = ((quick.falsify_budget_episodes, quick.falsify_budget_s) if ctx.quick
              else (study.budget_episodes, study.budget_s))
    notes, jobs = [], []
    for name in study.navigators:
        if navigator_source(name, ctx.root) is None:
            notes.append(f"falsification: navigator {name} not found; skipped")
            continue
        jobs.append(_job(ctx, name, budget))
    found = {job.key: ctx.store.get_meta(job.key) for job in jobs}
    pending = Pending(ctx, jobs, notes, found)
    missing = [job for job in jobs if found[job.key] is None]
    if ctx.cfg.workers <= 1:
        for job in missing:
            found[job.key] = falsify_job(job)
            ctx.store.put_meta(job.key, found[job.key])
        return pending
    spawn = multiprocessing.get_context("spawn")
    for job in missing:
        mine, theirs = spawn.Pipe(duplex=False)
        process = spawn.Process(target=_search, args=(job, theirs), daemon=True)
        process.start()
        theirs.close()
        pending.running.append((job, process, mine))
    return pending


def _job(ctx: CampaignContext, name: str, budget: tuple[int, float | None]) -> _FalsifyJob:
    study = ctx.cfg.falsification
    fields = navigator_fields(name, ctx.root)
    episodes, guard_s = budget
    inputs = [fields["navigator_sha256"] or name, str(study.shield), episodes, guard_s,
              study.size, ctx.cfg.seed, ctx.cfg.max_steps]
    return _FalsifyJob(ctx.meta_key("falsify", inputs), name, str(fields["navigator_path"]),
                       str(study.shield), study.size, guard_s, ctx.cfg.seed,
                       ctx.cfg.max_steps, episodes)


def _search(job: _FalsifyJob, conn: Connection) -> None:
    """A search process: the result, or the error's one-line text, through the pipe."""
    try:
        conn.send(("ok", falsify_job(job)))
    except Exception as exc:  # reported by the parent, which names the navigator
        conn.send(("error", f"{type(exc).__name__}: {exc}"))
    finally:
        conn.close()


def _receive(job: _FalsifyJob, process: Any, conn: Connection) -> dict[str, Any]:
    try:
        status, value = conn.recv()
    except EOFError:
        process.join()
        raise InputError(f"falsification of {job.name}: its search process ended without a "
                         f"result (exit code {process.exitcode}); run the campaign again") from None
    process.join()
    if status != "ok":
        raise InputError(f"falsification of {job.name}: {value}")
    return value


def falsify_job(job: _FalsifyJob) -> dict[str, Any]:
    """One navigator's minimal counterexamples."""
    from assure.evaluation.build import build_navigator
    from assure.scenarios.falsify import FalsifyOptions, falsify
    navigator = build_navigator(job.path, job.shield)
    result = falsify(navigator, job.size, job.guard_s, seed=job.seed,
                     options=FalsifyOptions(max_steps=job.max_steps),
                     budget_episodes=job.episodes)
    # Wall time differs run to run; the evidence keeps only what the seed fixes.
    found = {k: v for k, v in result.to_dict().items() if k != "elapsed_s"}
    found["counterexamples"] = [_named(lay, job.name) for lay in found["counterexamples"]]
    if isinstance(found.get("smallest"), dict):
        found["smallest"] = _named(found["smallest"], job.name)
    return {**found, "navigator": job.name, "shield": job.shield}


def _named(layout: dict[str, Any], name: str) -> dict[str, Any]:
    """Tag a counterexample with the navigator's name in the config, not its absolute path
    (which would tie the evidence to the machine it ran on)."""
    tags = [f"navigator={name}" if str(t).startswith("navigator=") else t
            for t in layout.get("tags") or []]
    return {**layout, "tags": tags}
