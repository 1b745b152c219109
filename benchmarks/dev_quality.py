"""Issue 27: a policy's quality on development layouts, per shield and RTA setting.

For each shield (``--shields off,mask,mask+rta``) and, behind a shield with the RTA, each
stuck-monitor setting (``--variant window=W,max_visits=V[,max_takeovers=T,...]``; none:
the defaults), this runs the policy on the paper's eight configurations and on the
edge-case suite, and prints per configuration the successes, collisions, timeouts,
success over solvable layouts, the fallback share of moves, the RTA takeovers, the mean
length of a successful episode (the path length) and SPL, then the suite's families.

Selection must not use the release evidence, so the layouts are not the default
campaign's: the paper configurations are drawn with ``paper_seed(DEV_BASE, size, k)``
(assure.campaign.plan), and the campaign only draws ``paper_seed(seed, ...)`` and
``paper_seed(seed + 1, ...)`` with its seed 0 (layouts of the paper and of the fault
configurations); ``paper_seed(b, size, k)`` lies in ``[b*1000003 + 32032,
b*1000003 + 64512]``, so base 27 can meet neither. The edge-case suite is regenerated
from scenarios/edge-cases.yaml with every entry's seed offset by ``EDGE_OFFSET`` (the
release suite uses 2026). Moves are sampled, as the campaign does, with per-run seeds.

    .venv/bin/python benchmarks/dev_quality.py --policy policies/ppo-lstm-16 \
        [--shields off,mask,mask+rta] [--variant window=24,max_visits=3 --variant ...] \
        [--episodes 2000] [--configs 32/256,64/512 | --no-paper] [--json out.json]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

import numpy as np
import torch

from assure.campaign.plan import paper_seed
from assure.evaluation.metrics import summarize
from assure.evaluation.runner import EvalResult, evaluate_layouts, run_batch
from assure.navigators.registry import make_navigator
from assure.scenarios.generate import generate_from_spec
from assure.scenarios.suite_spec import load_suite_spec
from assure.shield import RTAOptions, ShieldMode
from assure.world.sampling import sample_layouts

ROOT = Path(__file__).resolve().parents[1]
EDGE = ROOT / "scenarios" / "edge-cases.yaml"
DEV_BASE = 27
"""Base of the development layout seeds (the default campaign uses bases 0 and 1)."""
EDGE_OFFSET = 27_000
"""Added to every edge-case entry's seed: a development copy of the suite."""
CONFIGS = ((32, 32), (32, 64), (32, 128), (32, 256), (64, 64), (64, 128), (64, 256), (64, 512))
CHUNK = 500
MAX_STEPS = 1000
KEYS = ("successes", "collisions", "timeouts", "success_rate_solvable", "fallback_share",
        "rta_takeovers", "takeover_episodes", "mean_success_length", "spl")


def parse_variant(text: str) -> RTAOptions:
    fields = {f.name for f in dataclasses.fields(RTAOptions)}
    values: dict[str, int] = {}
    for part in filter(None, text.split(",")):
        key, _, value = part.partition("=")
        if key not in fields:
            raise SystemExit(f"dev_quality: error: --variant {text}: unknown option {key!r} "
                             f"(one of {sorted(fields)})")
        values[key] = int(value)
    return RTAOptions(**values)


def dev_edge_layouts() -> list:
    spec = load_suite_spec(EDGE)
    entries = tuple(dataclasses.replace(e, seed=e.seed + EDGE_OFFSET) for e in spec.entries)
    return generate_from_spec(dataclasses.replace(spec, entries=entries))


def with_takeover_episodes(result: EvalResult) -> dict[str, Any]:
    """summarize(), plus the episodes in which the fallback took over at least once."""
    out = summarize(result)
    if "rta_takeovers" in result.columns:
        out["takeover_episodes"] = int((result.columns["rta_takeovers"] > 0).sum())
    return out


def paper_run(navigator, size: int, k: int, episodes: int) -> dict[str, Any]:
    seed = paper_seed(DEV_BASE, size, k)
    layouts = sample_layouts((size, size), k, episodes, seed)
    parts = [run_batch(navigator, layouts.subset(slice(i, min(i + CHUNK, episodes))),
                       seed=seed * 7919 + i, max_steps=MAX_STEPS)
             for i in range(0, episodes, CHUNK)]
    cols = {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}
    return with_takeover_episodes(EvalResult(navigator.name, False, cols))


def edge_run(navigator, layouts: list) -> dict[str, Any]:
    result = evaluate_layouts(navigator, layouts, seed=EDGE_OFFSET, max_steps=MAX_STEPS)
    fams: dict[str, dict[str, int]] = defaultdict(lambda: {"episodes": 0, "successes": 0})
    for lay, outcome in zip(layouts, result.columns["outcome"], strict=True):
        fams[lay.tags[0]]["episodes"] += 1
        fams[lay.tags[0]]["successes"] += int(outcome == "success")
    return {**with_takeover_episodes(result), "families": dict(fams)}


def fmt(value: Any) -> str:
    if value is None:
        return "-"
    return f"{value:.4f}" if isinstance(value, float) else str(value)


def runs(shields: str, variants: list[str] | None) -> list[tuple[str, RTAOptions | None]]:
    """(shield, RTA options) pairs: every variant behind each shield with the RTA part."""
    out: list[tuple[str, RTAOptions | None]] = []
    for shield in shields.split(","):
        if ShieldMode.parse(shield).has("rta"):
            out.extend((shield, parse_variant(v)) for v in variants or [""])
        else:
            out.append((shield, None))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--policy", required=True, help="policy folder")
    parser.add_argument("--shields", default="mask+rta", help="e.g. off,mask,mask+rta")
    parser.add_argument("--variant", action="append", default=None,
                        help="RTA options, e.g. window=48,max_visits=4 (repeatable)")
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--configs", default=None, help="e.g. 32/256,64/512 (default: all eight)")
    parser.add_argument("--no-edge", action="store_true", help="skip the edge-case suite")
    parser.add_argument("--no-paper", action="store_true",
                        help="skip the paper configurations (the suite's copy only)")
    parser.add_argument("--json", default=None)
    args = parser.parse_args()
    torch.set_num_threads(1)
    configs = () if args.no_paper else CONFIGS if not args.configs else tuple(
        tuple(int(x) for x in c.split("/")) for c in args.configs.split(","))
    edge = [] if args.no_edge else dev_edge_layouts()
    out, t0 = [], time.time()
    for shield, options in runs(args.shields, args.variant):
        navigator = ShieldMode.parse(shield).wrap(make_navigator(args.policy), rta=options)
        rows = [{"config": f"{s}/{k}", **paper_run(navigator, s, k, args.episodes)}
                for s, k in configs]
        if edge:
            rows.append({"config": "edge-cases", **edge_run(navigator, edge)})
        shown = "" if options is None else str(dataclasses.asdict(options))
        print(f"\n== {args.policy} {shield} {shown}   ({time.time() - t0:.0f} s)")
        print(f"{'':<22}" + "".join(r["config"].rjust(11) for r in rows))
        for key in KEYS:
            if any(r.get(key) is not None for r in rows):
                print(f"{key:<22}" + "".join(fmt(r.get(key)).rjust(11) for r in rows))
        if edge:
            fams = rows[-1]["families"]
            print("  " + "  ".join(f"{f} {d['successes']}/{d['episodes']}"
                                   for f, d in sorted(fams.items())), flush=True)
        out.append({"shield": shield, "options": options and dataclasses.asdict(options),
                    "rows": rows})
    if args.json:
        Path(args.json).write_text(json.dumps({"policy": args.policy, "episodes": args.episodes,
                                               "dev_base": DEV_BASE, "edge_offset": EDGE_OFFSET,
                                               "results": out}, indent=1, default=str),
                                   encoding="utf-8")


if __name__ == "__main__":
    main()
