"""``assure run-campaign``: the main job."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from assure.campaign.run import run_campaign
from assure.report.text_tables import format_tables

DEFAULT_CONFIG = "scenarios/campaign.yaml"


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("run-campaign", help="evaluate, check every requirement, write the report")
    p.add_argument("--config", default=DEFAULT_CONFIG, help=f"campaign YAML ({DEFAULT_CONFIG})")
    p.add_argument("--quick", action="store_true", help="a smoke run of every phase (< 1 min)")
    p.add_argument("--out", default=None, metavar="DIR",
                   help="output folder (default: the config's output); writes report.html, "
                   "evidence.json, junit.xml, summary.md, argument.gsn.yaml, results.json, "
                   "campaign.sqlite (+ .lock) and suites/NAME.json there, never over an input")
    p.add_argument("--backend", choices=("local", "ray"), default=None, help="where units run")
    p.add_argument("--workers", type=int, default=None, help="parallel workers")
    p.add_argument("--candidate", action="append", default=None, metavar="DIR[@SHIELD]",
                   help="a candidate to judge (repeatable; replaces the config's candidates; "
                   "the shield defaults to mask+rta)")
    p.add_argument("--baseline", default=None, metavar="RELEASE",
                   help="the release (or the released model's evidence folder): the report "
                   "and summary.md "
                   "open with what changed since (as assure gate --baseline judges it)")
    p.set_defaults(run=run)


class ProgressLines:
    """Progress for CI logs (stdout not a terminal): a line when a phase starts and ends and
    one every 10% of its work units, each with the elapsed time, flushed at once (a log
    that shows nothing for minutes looks like a hung job)."""

    def __init__(self, stream=None) -> None:
        # stdout, where the log shows it in order with the results; stderr is for errors.
        self.stream = stream or sys.stdout
        self.t0 = time.monotonic()
        self.shown: dict[str, int] = {}
        """Per phase, the last tenth reported (-1: started)."""

    def __call__(self, phase: str, done: int, total: int) -> None:
        if phase not in self.shown:
            self.shown[phase] = -1
            units = f" ({total} work units)" if phase == "evaluate" else ""
            self._say(f"{phase}: start{units}")
        if done >= total:
            if self.shown.pop(phase, None) is not None:
                self._say(f"{phase}: done" + (f", {total} work units" if phase == "evaluate"
                                              else ""))
            return
        tenth = done * 10 // total
        if tenth > max(self.shown[phase], 0):
            self.shown[phase] = tenth
            self._say(f"{phase}: {done * 100 // total}% ({done} of {total} work units)")

    def _say(self, text: str) -> None:
        elapsed = int(time.monotonic() - self.t0)
        print(f"[{elapsed // 60:3d}:{elapsed % 60:02d}] {text}", file=self.stream, flush=True)


def progress_reporter() -> object:
    """Bars on a terminal, else lines (CI)."""
    return _Bars() if sys.stdout.isatty() and sys.stderr.isatty() else ProgressLines()


class _Bars:
    """One tqdm bar per phase, on stderr, only on a terminal."""

    def __init__(self) -> None:
        self.bars: dict[str, object] = {}

    def __call__(self, phase: str, done: int, total: int) -> None:
        from tqdm import tqdm

        bar = self.bars.get(phase)
        if bar is None:
            bar = self.bars[phase] = tqdm(total=total, desc=phase, unit="unit",
                                          disable=not sys.stderr.isatty())
        bar.update(done - bar.n)
        if done >= total:
            bar.close()
            self.bars.pop(phase)


def run(args: argparse.Namespace) -> int:
    if args.baseline is not None:
        from assure.gate.decision import EvidenceFolder
        from assure.gate.release_diff import evidence_of

        # refused now, not after the work; a release is read through its evidence copy
        EvidenceFolder.read(evidence_of(Path(args.baseline)), "--baseline")
    outcome = run_campaign(args.config, quick=args.quick, out=args.out,
                           backend=args.backend, workers=args.workers,
                           progress=progress_reporter(), candidates=args.candidate,
                           baseline=args.baseline)
    print(format_tables(outcome.results["runs"]))
    for note in outcome.notes:
        print(f"note: {note}")
    print()
    for case in outcome.evidence.cases:
        name = case.candidate["name"] if case.candidate else "no candidate: every run"
        print(f"candidate {name}: {case.verdict}")
        for req in case.requirements:
            flag = "required" if req.required else "informational"
            print(f"  {req.verdict:<12} {req.id} ({flag})")
    out = outcome.out_dir
    names = ", ".join(str(out / n) for n in ("report.html", "evidence.json", "junit.xml",
                                             "summary.md", "argument.gsn.yaml"))
    print(f"\nwrote {names} ({outcome.n_units_run} work units evaluated now, the rest "
          "resumed)")
    print(f"verdict: {outcome.evidence.verdict} (gate it with: assure gate --evidence {out})")
    return 0
