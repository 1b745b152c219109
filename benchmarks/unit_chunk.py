"""The default campaign's paper units cut into chunks of two sizes, timed alternately.

    python benchmarks/unit_chunk.py [--runs heuristic@off,policies/ppo@mask,...]
        [--chunks 500,2000] [--repeats 2]

Plans the default config's units (scenarios/campaign.yaml, release stream) once per chunk
size, keeps the paper units of the listed navigator@shield runs, and executes them in this
process with the campaign's own ``execute``, one chunk size after the other, ``--repeats``
times. Prints each pass's wall time, the ratio of the medians (first size over last) and
whether every episode's outcome and step count are the same under every size (the target:
identical; a unit's episodes draw from their own streams, so the cut must change nothing).
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np
import torch

import assure.training  # noqa: F401  (registers the policy-folder loader)
from assure.campaign import run as campaign_run
from assure.campaign.config import load_campaign
from assure.campaign.context import CampaignContext
from assure.campaign.plan import plan_units
from assure.campaign.store import ResultStore
from assure.campaign.streams import Stream, on_stream, stream_record
from assure.campaign.suites import prepare_suites
from assure.campaign.units import Unit, execute
from assure.safety import signing

DEFAULT_RUNS = ("heuristic@off,planner@off,policies/ppo@mask,policies/ppo-lstm-16@off,"
                "policies/ppo-lstm-16@mask,policies/ppo-lstm-16@mask+rta,policies/ppo-lstm-8@off")


def paper_units(config: Path, chunk: int, runs: set[tuple[str, str]]) -> list[Unit]:
    """The paper units of ``runs`` in the config's plan, cut into ``chunk`` episodes."""
    written = load_campaign(config)
    cfg = on_stream(written, Stream.RELEASE)
    root = (config.parent / cfg.root).resolve()
    declared = campaign_run.declared_candidates(cfg, None)
    cfg = campaign_run.with_candidates(cfg, root, declared).model_copy(update={"chunk": chunk})
    out = Path(tempfile.mkdtemp(prefix="assure-chunk-"))
    store = ResultStore(out / "c.sqlite", signing.store_secret())
    ctx = CampaignContext(cfg, config, root, out, store, False, tuple(declared),
                          stream_record(written, Stream.RELEASE))
    units, _ = plan_units(cfg, root, prepare_suites(ctx).prepared, False)
    return [u for u in units if u.kind == "paper" and (u.navigator, u.shield) in runs]


def fly(units: list[Unit]) -> tuple[float, dict[Any, tuple[list, list]]]:
    """Wall time of executing ``units``, and each run's outcomes and steps in episode order."""
    t0 = time.perf_counter()
    parts: dict[Any, list] = {}
    for unit in units:
        col = execute(unit)
        parts.setdefault((unit.navigator, unit.shield, unit.suite), []).append(
            (unit.start, col["outcome"], col["steps"]))
    wall = time.perf_counter() - t0
    runs = {}
    for key, got in parts.items():
        got.sort(key=lambda p: p[0])
        runs[key] = (np.concatenate([g[1] for g in got]).tolist(),
                     np.concatenate([g[2] for g in got]).tolist())
    return wall, runs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", type=Path, default=Path("scenarios/campaign.yaml"))
    parser.add_argument("--runs", default=DEFAULT_RUNS, help="navigator@shield, comma-separated")
    parser.add_argument("--chunks", default="500,2000")
    parser.add_argument("--repeats", type=int, default=2)
    args = parser.parse_args()
    torch.set_num_threads(1)
    runs = {tuple(r.split("@", 1)) for r in args.runs.split(",")}
    chunks = [int(c) for c in args.chunks.split(",")]
    plans = {c: paper_units(args.config.resolve(), c, runs) for c in chunks}
    for c in chunks:
        print(f"chunk {c}: {len(plans[c])} units")
    for unit in plans[chunks[-1]][:2]:
        execute(unit)  # load the navigators before timing (a campaign worker does it once)
    walls: dict[int, list[float]] = {c: [] for c in chunks}
    seen: dict[int, dict] = {}
    for _ in range(args.repeats):
        for c in chunks:
            wall, seen[c] = fly(plans[c])
            walls[c].append(wall)
            print(f"chunk {c}: {wall:.1f} s", flush=True)
    same = all(seen[c] == seen[chunks[0]] for c in chunks)
    ratio = statistics.median(walls[chunks[0]]) / statistics.median(walls[chunks[-1]])
    print(f"ratio of medians, chunk {chunks[0]} over {chunks[-1]}: {ratio:.2f}x")
    print(f"outcomes and steps identical episode by episode: {same}")
    raise SystemExit(0 if same else 1)


if __name__ == "__main__":
    main()
