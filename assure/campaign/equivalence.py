"""The campaign's equivalence phase: for each candidate that names a deployment artifact,
fly the artifact against its policy (:mod:`assure.evaluation.equivalence`).

On the campaign's paper configurations (its quick ones under ``--quick``) with its seed,
episodes and step limit; without a paper section, on the equivalence defaults. Stored under
both files' hashes and the code, so a re-run repeats it only when one of them changed.
Judged by REQ-015 (assure/data/requirements.yaml) on ``equivalence.<candidate>``.
"""

from __future__ import annotations

from dataclasses import asdict
from typing import Any

from assure.campaign.context import CampaignContext
from assure.campaign.plan import paper_configs
from assure.fileio import sha256_file
from assure.navigators.manifest import manifest_sha256
from assure.results.candidate import Candidate


def deployment_equivalence(ctx: CampaignContext, candidates: list[Candidate]
                           ) -> dict[str, Any] | None:
    """Equivalence evidence keyed by candidate name (None when no candidate names one)."""
    found = {c.name: _one(ctx, c) for c in candidates if c.deployment}
    return found or None


def _options(ctx: CampaignContext) -> Any:
    from assure.evaluation.equivalence import EquivalenceOptions

    configs, episodes = paper_configs(ctx.cfg, ctx.quick)
    defaults = EquivalenceOptions()
    return EquivalenceOptions(
        configurations=tuple(configs) or defaults.configurations,
        episodes=episodes or defaults.episodes, seed=ctx.cfg.seed,
        max_steps=ctx.cfg.max_steps, deterministic=ctx.cfg.deterministic)


def _one(ctx: CampaignContext, candidate: Candidate) -> dict[str, Any]:
    from assure.evaluation.equivalence import equivalence_evidence

    policy, artifact = ctx.root / candidate.policy, ctx.root / str(candidate.deployment)
    options = _options(ctx)
    inputs = [manifest_sha256(policy), sha256_file(artifact), asdict(options)]

    def compute() -> dict[str, Any]:
        found = equivalence_evidence(policy, artifact, options)
        # Relative names: the evidence reads the same wherever the campaign root is.
        return {**found, "reference": candidate.policy, "artifact": candidate.deployment}

    return ctx.cached("equivalence", inputs, compute)
