"""Issue 27: how low can the fallback share go behind ``mask+rta`` at the deployed monitor?

The fallback share counts the moves the RTA's fallback flies once the stuck monitor fires
(no new best Manhattan distance to the goal for ``window`` steps, or a cell visited more
than ``max_visits`` times; assure.shield.monitor). It depends on the layout as well as the
navigator: where every good route leads away from the goal for a while, the monitor fires
on it. This measures the share of two navigators that no learned policy of the paper's
kind can beat by much. They choose nothing (nothing is trained or tuned on them), so they
may also be flown on the release stream, where the issue's targets are measured:

- ``planner``: the complete freespace planner (assure.navigators.planner), which senses
  what the drone senses, as the learned policies do, and never gives up;
- ``oracle``: a navigator that is handed the true obstacle map and flies a shortest path
  (among equally short moves, one that brings it nearer the goal by Manhattan distance,
  then the first of N, E, S, W). No drone knows its map; this is a control, not a
  navigator that could ship.

Moves of the oracle are deterministic, so the oracle's share is the share of the shortest
routes themselves. A navigator that only senses its neighbours has to explore, so its
routes are longer than the oracle's.

Streams (``--stream``): ``bench``, the layouts of benchmarks/dev_quality.py (paper layouts
from base 27, the suite's development copy); ``development`` and ``release``, the default
campaign's paper layouts on that stream (scenarios/campaign.yaml), with the suite's
development copy and the designed suite (scenarios/edge-cases.yaml) respectively. Every
navigator here moves deterministically, so the figures depend on the layouts alone.

    .venv/bin/python benchmarks/share_floor.py [--stream release] [--episodes 2000] \
        [--configs 32/256,64/512]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from dev_quality import CHUNK, DEV_BASE, EDGE_OFFSET, MAX_STEPS, dev_edge_layouts  # noqa: E402

from assure.campaign.config import load_campaign  # noqa: E402
from assure.campaign.plan import paper_seed  # noqa: E402
from assure.campaign.streams import Stream, on_stream  # noqa: E402
from assure.evaluation.metrics import summarize  # noqa: E402
from assure.evaluation.runner import EvalResult, run_batch  # noqa: E402
from assure.navigators.base import Navigator  # noqa: E402
from assure.navigators.planner import PlannerNavigator  # noqa: E402
from assure.results.layout_source import RandomLayouts  # noqa: E402
from assure.scenarios import generate_suite  # noqa: E402
from assure.shield import ShieldMode  # noqa: E402
from assure.world.actions import MOVES  # noqa: E402
from assure.world.batch import LayoutBatch, group_by_size  # noqa: E402
from assure.world.geometry import UNREACHABLE, distance_fields  # noqa: E402
from assure.world.gridbatch import View  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


class OracleNavigator(Navigator):
    """Shortest paths on the true map of a given batch (row r flies layout r)."""

    name = "oracle"
    stochastic = False

    def __init__(self, layouts: LayoutBatch) -> None:
        self.field = distance_fields(layouts.blocked, layouts.goal)
        self.size = layouts.size

    def distribution(self, view: View, state: Any) -> tuple[np.ndarray, Any]:
        n = len(view.position)
        pos = np.clip(view.position, 0, np.array(self.size) - 1)
        nb = pos[:, None, :] + MOVES[None, :, :]
        on = ((nb >= 0) & (nb < np.array(self.size))).all(axis=2)
        x = np.clip(nb[..., 0], 0, self.size[0] - 1)
        y = np.clip(nb[..., 1], 0, self.size[1] - 1)
        rows = np.arange(n)[:, None]
        values = np.where(on, self.field[rows, x, y], UNREACHABLE)
        here = self.field[np.arange(n), pos[:, 0], pos[:, 1]]
        down = (values == here[:, None] - 1) & (here[:, None] != UNREACHABLE)
        nearer = np.abs(nb - view.goal[:, None, :]).sum(axis=2) < \
            np.abs(pos - view.goal).sum(axis=1)[:, None]
        score = down * 2 + (down & nearer)  # a shortest move, then one that gets nearer
        probs = np.zeros((n, 4), dtype=np.float32)
        best = score.argmax(axis=1)
        probs[np.arange(n), best] = score.max(axis=1) > 0
        return probs, state


def shielded(navigator: Navigator) -> Navigator:
    return ShieldMode.parse("mask+rta").wrap(navigator)


def run(kind: str, batch: LayoutBatch, seed: int,
        index: np.ndarray | None = None) -> dict[str, np.ndarray]:
    inner = OracleNavigator(batch) if kind == "oracle" else PlannerNavigator()
    return run_batch(shielded(inner), batch, seed=seed, index=index, max_steps=MAX_STEPS)


def stream_layouts(stream: str) -> tuple[int, list]:
    """The base of the paper layouts' seeds and the edge-case suite of ``stream``."""
    if stream == "bench":
        return DEV_BASE, dev_edge_layouts()
    cfg = on_stream(load_campaign(ROOT / "scenarios" / "campaign.yaml"), Stream(stream))
    suite = generate_suite(ROOT / "scenarios" / "edge-cases.yaml") if stream == "release" \
        else dev_edge_layouts()
    return cfg.seed, suite


def paper(kind: str, base: int, size: int, k: int, episodes: int) -> dict[str, Any]:
    seed = paper_seed(base, size, k)
    layouts = RandomLayouts(size, k, seed, episodes).batch()
    parts = [run(kind, layouts.subset(slice(i, min(i + CHUNK, episodes))), seed * 7919 + i)
             for i in range(0, episodes, CHUNK)]  # as dev_quality.paper_run draws them
    return columns_summary(kind, parts)


def edge(kind: str, suite: list) -> dict[str, Any]:
    """The suite's summary, and per family its fallback moves and takeover episodes."""
    groups = group_by_size(suite)
    parts = [run(kind, batch, EDGE_OFFSET, np.asarray(idx)) for idx, batch in groups]
    out = columns_summary(kind, parts)
    families: dict[str, list[int]] = {}
    for (idx, _), part in zip(groups, parts, strict=True):
        for i, moves, takeovers in zip(idx, part["fallback_steps"], part["rta_takeovers"],
                                       strict=True):
            row = families.setdefault(suite[i].tags[0], [0, 0])
            row[0] += int(moves)
            row[1] += int(takeovers > 0)
    out["families"] = families
    return out


def columns_summary(kind: str, parts: list[dict[str, np.ndarray]]) -> dict[str, Any]:
    cols = {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}
    out = summarize(EvalResult(kind, True, cols))
    out["takeover_episodes"] = int((cols["rta_takeovers"] > 0).sum())
    out["moves"] = int(cols["steps"].sum())
    ok = cols["optimal"] != UNREACHABLE  # on an unsolvable layout the fallback flies until
    out["fallback_share_solvable"] = float(  # it has proved the goal unreachable
        cols["fallback_steps"][ok].sum() / max(int(cols["steps"][ok].sum()), 1))
    return out


KEYS = ("successes", "collisions", "success_rate_solvable", "fallback_share",
        "fallback_share_solvable",
        "fallback_steps", "moves", "rta_takeovers", "takeover_episodes", "mean_success_length")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--configs", default="32/32,32/64,32/128,32/256,64/64,64/128,64/256,64/512")
    parser.add_argument("--stream", choices=("bench", "development", "release"),
                        default="bench")
    args = parser.parse_args()
    base, suite = stream_layouts(args.stream)
    configs = [tuple(int(x) for x in c.split("/")) for c in args.configs.split(",")]
    for kind in ("oracle", "planner"):
        t0 = time.time()
        rows = [(f"{s}/{k}", paper(kind, base, s, k, args.episodes)) for s, k in configs]
        rows.append(("edge-cases", edge(kind, suite)))
        print(f"\n== {kind} behind mask+rta, default monitor, {args.stream} stream "
              f"({time.time() - t0:.0f} s)")
        print(f"{'':<22}" + "".join(name.rjust(11) for name, _ in rows))
        for key in KEYS:
            cells = [r.get(key) for _, r in rows]
            print(f"{key:<22}" + "".join(
                (f"{v:.4f}" if isinstance(v, float) else str(v)).rjust(11) for v in cells))
        print("  edge-case suite, fallback moves (takeover episodes): " + ", ".join(
            f"{fam} {m} ({e})" for fam, (m, e) in sorted(rows[-1][1]["families"].items())))


if __name__ == "__main__":
    main()
