"""Where a campaign's time goes: per phase, per kind of work unit, and the top functions.

    python benchmarks/campaign_profile.py [--config scenarios/campaign.yaml] [--scale 0.25]
        [--top 25] [--no-profile] [--quick]

Runs the config in this process on one worker (so cProfile sees every unit) with the
paper's and the fault study's episode counts multiplied by ``--scale`` (a reduced default
campaign: the same units, fewer episodes), from an empty folder and then once more on the
finished store. Prints the wall time of each phase, the time of the evaluation phase split
by unit kind (navigator family x shield x paper/suite/fault), and the functions with the
most time of their own.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import pstats
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

import yaml

from assure.campaign import run as campaign_run
from assure.campaign.units import Unit


def reduced_config(config: Path, scale: float, folder: Path) -> Path:
    """A copy of ``config`` with its episode counts scaled, rooted where the original is."""
    data = yaml.safe_load(config.read_text())
    data["root"] = str((config.parent / data.get("root", ".")).resolve())
    if data.get("paper"):
        data["paper"]["episodes"] = max(1, round(data["paper"]["episodes"] * scale))
    if data.get("faults") and "episodes" in data["faults"]:
        data["faults"]["episodes"] = max(1, round(data["faults"]["episodes"] * scale))
    path = folder / config.name
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


def unit_kind(unit: Unit) -> str:
    """navigator family / shield / run kind, e.g. ``lstm / mask+rta / fault``."""
    name = unit.navigator.rstrip("/").rsplit("/", 1)[-1]
    family = ("lstm" if "lstm" in name else "mlp") if "/" in unit.navigator else name
    run = unit.kind if unit.fault == "none" else "fault"
    return f"{family} / {unit.shield} / {run}"


class Timer:
    """Phase wall times from the campaign's progress callback; unit times by kind."""

    def __init__(self) -> None:
        self.phase_start: dict[str, float] = {}
        self.phases: dict[str, float] = {}
        self.kinds: dict[str, list[float]] = defaultdict(list)

    def progress(self, phase: str, done: int, total: int) -> None:
        now = time.perf_counter()
        if done == 0:
            self.phase_start[phase] = now
        if done == total:
            self.phases[phase] = now - self.phase_start.get(phase, now)
            print(f"  ({phase} done: {self.phases[phase]:.1f} s)", file=sys.stderr, flush=True)

    def timed_execute(self, execute: Any) -> Any:
        def run(unit: Unit) -> Any:
            t0 = time.perf_counter()
            out = execute(unit)
            self.kinds[unit_kind(unit)].append(time.perf_counter() - t0)
            return out
        return run


def run_once(config: Path, out: Path, profile: bool, quick: bool = False
             ) -> tuple[float, Timer, pstats.Stats | None]:
    timer = Timer()
    original = campaign_run.execute
    campaign_run.execute = timer.timed_execute(original)
    profiler = cProfile.Profile() if profile else None
    t0 = time.perf_counter()
    try:
        if profiler:
            profiler.enable()
        campaign_run.run_campaign(config, out=out, workers=1, backend="local",
                                  progress=timer.progress, quick=quick)
    finally:
        if profiler:
            profiler.disable()
        campaign_run.execute = original
    wall = time.perf_counter() - t0
    return wall, timer, pstats.Stats(profiler) if profiler else None


def show(title: str, wall: float, timer: Timer, stats: pstats.Stats | None, top: int) -> None:
    print(f"\n== {title}: {wall:.1f} s")
    print("phase                 wall s")
    for phase, secs in timer.phases.items():
        print(f"  {phase:<18} {secs:8.2f}")
    if timer.kinds:
        total = sum(sum(v) for v in timer.kinds.values())
        print(f"evaluation by unit kind (sum {total:.1f} s)")
        print("  kind                                     units   total s   per unit s  share")
        for kind, secs in sorted(timer.kinds.items(), key=lambda kv: -sum(kv[1])):
            print(f"  {kind:<40} {len(secs):5d} {sum(secs):9.2f} {sum(secs) / len(secs):11.3f}"
                  f"  {sum(secs) / total:5.1%}")
    if stats is not None:
        buf = io.StringIO()
        stats.stream = buf
        stats.sort_stats("tottime").print_stats(top)
        lines = buf.getvalue().splitlines()
        start = next(i for i, line in enumerate(lines) if "ncalls" in line)
        print(f"top {top} functions by own time")
        print("\n".join(lines[start:]))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="scenarios/campaign.yaml", type=Path)
    parser.add_argument("--scale", type=float, default=0.25,
                        help="multiplies the paper's and the fault study's episodes")
    parser.add_argument("--top", type=int, default=25)
    parser.add_argument("--no-profile", action="store_true", help="phase and unit times only")
    parser.add_argument("--quick", action="store_true", help="the config's --quick mode")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        config = reduced_config(args.config, args.scale, Path(tmp))
        out = Path(tmp) / "out"
        for title in ("from an empty folder", "again on the finished store"):
            wall, timer, stats = run_once(config, out, not args.no_profile, args.quick)
            show(f"{title} (scale {args.scale})", wall, timer, stats, args.top)
    sys.stdout.flush()


if __name__ == "__main__":
    main()
