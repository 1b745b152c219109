"""The campaign's rare-event phase: each ``rare_events`` entry as one ``assure estimate``.

An entry (assure.campaign.config_rare) is estimated from the campaign's seed (its
stream's): the layouts of ``--size``/``--obstacles`` from that seed, every episode's draws
from (seed, episode index) (assure.rare.sampler), so the figures are exactly those of the
``assure estimate`` command each record names. Each estimate is stored under its inputs
and the code, so a resumed campaign re-runs none, and an edited entry only its own.
Under ``--quick`` each budget is cut to ``quick.rare_episodes``.
"""

from __future__ import annotations

import shlex
from dataclasses import dataclass
from typing import Any

from assure.campaign.config_rare import RareEventEntry
from assure.campaign.context import CampaignContext, Found
from assure.campaign.plan import navigator_fields, shield_fields
from assure.rare.estimate import METHOD
from assure.results.rare_section import RareEventsSection
from assure.shield.modes import ShieldMode
from assure.shield.risk_declaration import risk_record


@dataclass(frozen=True)
class Job:
    """One estimate to make: an entry resolved to a navigator, shield and budget."""

    entry: int
    """Index of its entry in ``rare_events``."""
    navigator: str
    """As the config names it (a baseline or a policy folder relative to the root)."""
    candidate: str | None
    """The candidate it was made for (``navigator: candidates``), else None."""
    shield: str
    risk: str
    """The risk part's declared model ('' without it)."""
    size: int
    n_obstacles: int
    fault: str
    event: str
    episodes: int
    """The budget flown (cut under ``--quick``)."""
    confidence: float
    min_ess: float
    seed: int
    max_steps: int

    def command(self) -> str:
        """The ``assure estimate`` command (run from the campaign's root) that makes it."""
        args = ["assure", "estimate", "--navigator", self.navigator, "--shield", self.shield]
        record = risk_record(self.risk)
        if record is not None:
            args += ["--assume", record["assume"], "--risk-delta", repr(record["delta"]),
                     "--risk-fallback", record["fallback"]]
        args += ["--size", str(self.size), "--obstacles", str(self.n_obstacles),
                 "--fault", self.fault, "--event", self.event, "--episodes",
                 str(self.episodes), "--confidence", repr(self.confidence), "--min-ess",
                 repr(self.min_ess), "--seed", str(self.seed), "--max-steps",
                 str(self.max_steps)]
        return shlex.join(args)

    def identity(self) -> dict[str, Any]:
        """The record's fields that say what was estimated and how."""
        return {"entry": self.entry, "navigator": self.navigator, "candidate": self.candidate,
                "shield": self.shield, "risk": self.risk, "size": self.size,
                "n_obstacles": self.n_obstacles, "fault": self.fault, "seed": self.seed,
                "max_steps": self.max_steps, "budget": self.episodes,
                "min_ess": self.min_ess, "command": self.command()}


def plan_jobs(ctx: CampaignContext) -> tuple[list[Job], list[str]]:
    """Every estimate of the section in config order, and notes on the skipped ones."""
    cfg, jobs, notes = ctx.cfg, [], []
    for i, entry in enumerate(cfg.rare_events):
        budget = min(entry.episodes, cfg.quick.rare_episodes) if ctx.quick else entry.episodes
        common = {"entry": i, "size": entry.size, "n_obstacles": entry.obstacles,
                  "fault": entry.fault, "event": entry.event, "episodes": budget,
                  "confidence": entry.confidence, "min_ess": entry.min_ess,
                  "seed": cfg.seed, "max_steps": cfg.max_steps}
        if entry.for_candidates:
            if not ctx.candidates:
                notes.append(f"rare_events.{i}: navigator candidates, but the campaign judges "
                             "no candidate; skipped")
            for cand in ctx.candidates:
                jobs.append(Job(navigator=cand.policy, candidate=cand.name,
                                **_shield(ctx, entry, cand.shield, cand.risk), **common))
            continue
        jobs.append(Job(navigator=entry.navigator, candidate=None,
                        **_shield(ctx, entry, ShieldMode(), ""), **common))
    return jobs, notes


def _shield(ctx: CampaignContext, entry: RareEventEntry, default: ShieldMode,
            default_risk: str) -> dict[str, str]:
    """The entry's shield and its declared risk model (the default's when not given)."""
    if entry.shield is None or entry.shield == default:
        return {"shield": str(default), "risk": default_risk}
    return shield_fields(ctx.cfg, entry.shield)


def rare_events(ctx: CampaignContext) -> Found:
    """The ``rare_events`` section (None when the config lists no estimate)."""
    if not ctx.cfg.rare_events:
        return Found(None)
    jobs, notes = plan_jobs(ctx)
    records = [_estimate(ctx, job) for job in jobs]
    for r in records:
        if r["degenerate"]:  # the estimator's reason, with the campaign's key to raise
            budget = "quick.rare_episodes" if ctx.quick else f"rare_events.{r['entry']}.episodes"
            notes.append(f"rare_events.{r['entry']}: {r['navigator']} behind {r['shield']} "
                         f"under {r['fault']}: no bound: "
                         + r["degenerate"].replace("raise --episodes", f"raise {budget}"))
    section = {"method": METHOD, "estimates": records}
    RareEventsSection.from_dict(section)  # what results.json will hold is this format
    return Found(section, tuple(notes))


def _estimate(ctx: CampaignContext, job: Job) -> dict[str, Any]:
    fields = navigator_fields(job.navigator, ctx.root)
    inputs = [fields["navigator_sha256"] or job.navigator, job.shield, job.risk, job.size,
              job.n_obstacles, job.fault, job.event, job.episodes, job.confidence,
              job.min_ess, job.seed, job.max_steps]

    def compute() -> dict[str, Any]:
        from assure.evaluation.build import build_navigator
        from assure.rare.estimate import RareOptions, estimate_rare
        from assure.rare.events import FailureEvent
        from assure.rare.sampler import Setting
        from assure.shield.faults import parse_faults
        from assure.shield.risk_declaration import risk_options

        navigator = build_navigator(fields["navigator_path"], job.shield,
                                    risk_options(job.risk), reuse=True)
        setting = Setting(navigator, job.size, job.n_obstacles, parse_faults(job.fault),
                          FailureEvent(job.event), job.max_steps)
        found = estimate_rare(setting, RareOptions(job.episodes, job.confidence,
                                                   min_ess=job.min_ess), seed=job.seed)
        return {k: v for k, v in found.to_dict().items() if k != "method"}

    return {**job.identity(), **ctx.cached("rare-events", inputs, compute)}
