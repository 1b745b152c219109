"""``assure run-campaign``: the main job."""

from __future__ import annotations

import argparse
import sys

from assure.campaign.run import run_campaign, stderr_progress
from assure.campaign.tables import format_tables

DEFAULT_CONFIG = "scenarios/campaign.yaml"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run-campaign", help="evaluate, check every requirement, write the report")
    p.add_argument("--config", default=DEFAULT_CONFIG, help=f"campaign YAML ({DEFAULT_CONFIG})")
    p.add_argument("--quick", action="store_true", help="a smoke run of every phase (< 1 min)")
    p.add_argument("--out", default=None, help="output folder (default: the config's output)")
    p.add_argument("--backend", choices=("local", "ray"), default=None, help="where units run")
    p.add_argument("--workers", type=int, default=None, help="parallel workers")
    p.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    progress = stderr_progress if sys.stderr.isatty() else None
    outcome = run_campaign(args.config, quick=args.quick, out=args.out,
                           backend=args.backend, workers=args.workers, progress=progress)
    print(format_tables(outcome.results["runs"]))
    for note in outcome.notes:
        print(f"note: {note}")
    print()
    for req in outcome.evidence.requirements:
        flag = "required" if req.required else "informational"
        print(f"{req.verdict:<12} {req.id} ({flag})")
    out = outcome.out_dir
    print(f"\nwrote {out / 'report.html'}, {out / 'evidence.json'}, {out / 'junit.xml'} "
          f"({outcome.n_units_run} work units evaluated now, the rest resumed)")
    print(f"verdict: {outcome.evidence.verdict} (gate it with: assure gate --evidence {out})")
    return 0
