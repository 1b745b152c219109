"""The campaign's planner as the gate re-plans with it (assure.gate.recheck).

The gate sits below the campaign in assure/layers.py, so the campaign registers this
planner and its own ``execute`` with the gate on import: re-execution then runs exactly
the code a campaign runs, whatever its seed scheme.
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from assure.campaign.config import load_campaign
from assure.campaign.early_stop import monitored_claims
from assure.campaign.plan import PreparedSuite, plan_units, with_candidates
from assure.campaign.units import Unit, execute
from assure.errors import InputError
from assure.fileio import input_path, sha256_file
from assure.gate.recheck import register_executor
from assure.results.campaign_results import CampaignResults
from assure.results.candidate import Candidate
from assure.safety import default_requirements_path
from assure.world.suite import load_suite


def replan(folder: Path, root: Path, results: CampaignResults) -> list[Unit]:
    """The campaign's units as its own planner makes them from the recorded inputs (the
    config and the suite copies in ``folder/suites``; the gate has checked their hashes)."""
    name = (results.sources or {}).get("config")
    if not name:
        raise InputError(f"{folder / 'results.json'}: names no config; re-run the campaign")
    cfg = load_campaign(input_path(name, root))
    cfg = with_candidates(cfg, root, [Candidate.from_dict(c) for c in results.candidates])
    suites = []
    for entry in cfg.suites:
        path = folder / "suites" / f"{entry.name}.json"
        suites.append(PreparedSuite(entry.name, path, sha256_file(path),
                                    len(load_suite(path))))
    units, _ = plan_units(cfg, root, suites, results.quick)
    if cfg.early_stop is None:
        return units
    reqs = input_path(cfg.requirements, root) if cfg.requirements else \
        default_requirements_path()
    candidates = [Candidate.from_dict(c) for c in results.candidates]
    monitored, _ = monitored_claims(cfg, reqs, candidates, units)
    return [replace(u, monitored=True) if u.run_key in monitored else u for u in units]


def register() -> None:
    register_executor(replan, execute)
