"""``assure evaluate``: one navigator over a suite or n random episodes of one configuration."""

from __future__ import annotations

import argparse
import math
from pathlib import Path
from typing import Any

from assure import limits, strict_json
from assure.commands.shield_args import add_shield_argument, build_risk, build_route
from assure.errors import InputError
from assure.evaluation.build import build_disturbance, build_navigator
from assure.evaluation.metrics import summarize
from assure.evaluation.runner import evaluate_config, evaluate_layouts
from assure.fileio import atomic_write_text
from assure.outputs import check_file_target
from assure.shield.risk import risk_summary
from assure.world.actions import DEFAULT_MAX_STEPS
from assure.world.suite import load_suite


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("evaluate", help="evaluate a navigator (baseline, policy, ONNX, plugin)")
    p.add_argument("--navigator", required=True, help="heuristic, random, planner, a policy "
                   "dir, an .onnx file or a plugin (module:Class; docs/navigators.md)")
    where = p.add_mutually_exclusive_group(required=True)
    where.add_argument("--size", type=int, help="square grid side (with --obstacles)")
    where.add_argument("--suite", help="a layout suite file (JSON or JSON Lines)")
    p.add_argument("--obstacles", type=int, help="obstacles per random layout")
    p.add_argument("--episodes", type=int, default=None, help="random episodes (default 2000)")
    p.add_argument("--seed", type=int, default=0, help="seed of layouts and sampled moves")
    p.add_argument("--max-steps", type=int, default=DEFAULT_MAX_STEPS,
                   help=f"step limit per episode (default {DEFAULT_MAX_STEPS})")
    p.add_argument("--deterministic", action="store_true", help="most probable move, no sampling")
    add_shield_argument(p)
    p.add_argument("--assume", default=None,
                   help="risk and route parts' disturbance model (default "
                        "wind=0.05,sensor-miss=0.01)")
    p.add_argument("--risk-delta", type=float, default=None,
                   help="risk part's highest one-step collision probability (default 0.06)")
    p.add_argument("--risk-fallback", choices=["least-risky", "halt"], default=None,
                   help="risk part, when no move is under delta (default least-risky)")
    p.add_argument("--route-weight", type=float, default=None,
                   help="route part's steps of detour per unit of -log(survival) (default 120; "
                        "higher: fewer wind collisions, longer paths)")
    p.add_argument("--fault", default=None, help="fault models, e.g. sensor-miss=0.05,wind=0.1")
    p.add_argument("--records", default=None, metavar="FILE",
                   help="write per-episode records (JSON Lines) to this file (never one of "
                   "the inputs)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run)


def _check_args(args: argparse.Namespace) -> None:
    if args.size is not None:
        if args.obstacles is None:
            raise InputError("--obstacles: required with --size (e.g. --size 32 --obstacles 64)")
        limits.check_side(args.size)
        args.episodes = 2000 if args.episodes is None else args.episodes
        limits.check_int(args.episodes, "--episodes", 1, limits.MAX_EPISODES)
    elif args.obstacles is not None:
        raise InputError("--obstacles: goes with --size, not with --suite")
    elif args.episodes is not None:
        raise InputError("--episodes: goes with --size; a --suite runs each of its layouts once")
    limits.check_seed(args.seed)
    limits.check_int(args.max_steps, "--max-steps", 1, limits.MAX_STEPS)
    check_file_target(args.records, "--records", inputs=[args.suite, args.navigator])


def run(args: argparse.Namespace) -> int:
    _check_args(args)
    risk = build_risk(args.shield, args.assume, args.risk_delta, args.risk_fallback)
    route = build_route(args.shield, args.route_weight)
    navigator = build_navigator(args.navigator, args.shield, risk, route)
    disturbance, faults = build_disturbance(args.fault, "--fault")
    kw = {"deterministic": args.deterministic, "max_steps": args.max_steps,
          "disturbance": disturbance}
    if args.suite:
        layouts = load_suite(args.suite)
        if not layouts:
            raise InputError(f"--suite {args.suite}: holds no layouts; give at least one")
        result = evaluate_layouts(navigator, layouts, seed=args.seed, **kw)
    else:
        result = evaluate_config(
            navigator, args.size, args.obstacles, args.episodes, args.seed, **kw
        )
    summary = summarize(result)
    if math.isnan(summary["spl"]):  # strict JSON has no NaN: null, and why
        summary.update(spl=None, spl_undefined="no solvable layout: SPL averages over "
                       "solvable episodes only")
    if args.shield.has("risk"):
        summary.update(risk_summary(result.columns, risk))
    elif risk is not None:  # route alone: it prices the model, it has no delta or bound
        summary.update(risk_assume=risk.assumption)
    summary.update(navigator=args.navigator, shield=str(args.shield), faults=faults, seed=args.seed,
                   max_steps=args.max_steps, suite=args.suite, size=args.size,
                   n_obstacles=args.obstacles)
    if args.records:
        lines = "".join(strict_json.dumps(r) + "\n" for r in result.records())
        atomic_write_text(Path(args.records), lines)
    print(strict_json.dumps(summary, sort_keys=True) if args.json else _text(summary))
    return 0


def _text(s: dict[str, Any]) -> str:
    mode = "deterministic" if s["deterministic"] else "sampled"
    where = s["suite"] or f"{s['size']}x{s['size']} with {s['n_obstacles']} obstacles"
    return "\n".join([
        f"{s['navigator']} ({mode}, shield {s['shield']}) on {where}: {s['episodes']} episodes",
        f"  successes {s['successes']}  collisions {s['collisions']}  timeouts {s['timeouts']}"
        f"  halted {s['halted']}  (solvable {s['solvable']})",
        f"  mean reward {s['mean_reward']:.3f}  mean length {s['mean_length']:.1f}"
        f"  median {s['median_length']:.0f}  SPL "
        + ("undefined (no solvable layout)" if s["spl"] is None else f"{s['spl']:.3f}"),
        *_risk_text(s),
    ])


def _risk_text(s: dict[str, Any]) -> list[str]:
    if "risk_bound" not in s:
        return []
    rate = s["collisions"] / s["episodes"] if s["episodes"] else float("nan")
    return [f"  risk (assume {s['risk_assume']}, delta {s['risk_delta']:g}): collision rate "
            f"{rate:.4f}, analytic bound 1-(1-delta)^L {s['risk_bound']:.4f}; "
            f"{s['risk_excess_steps']} steps had no move under delta (outside the bound)"]
