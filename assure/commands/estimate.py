"""``assure estimate``: a rare failure probability by importance sampling (docs/rare.md)."""

from __future__ import annotations

import argparse
import math
import sys

from assure import limits, strict_json
from assure.commands.shield_args import add_shield_argument, build_risk, build_route
from assure.errors import InputError
from assure.evaluation.build import build_navigator
from assure.rare.estimate import RareEstimate, RareOptions, estimate_rare
from assure.rare.events import FailureEvent
from assure.rare.sampler import Setting
from assure.rare.tilt import event_models
from assure.shield.faults import parse_faults
from assure.world.actions import DEFAULT_MAX_STEPS


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("estimate", help="a rare failure probability with a confidence "
                       "interval, by importance sampling over fault events")
    p.add_argument("--navigator", required=True, help="as for evaluate (e.g. planner)")
    add_shield_argument(p)
    p.add_argument("--assume", default=None, help="risk and route parts' model (as evaluate)")
    p.add_argument("--risk-delta", type=float, default=None, help="risk part's delta")
    p.add_argument("--risk-fallback", choices=["least-risky", "halt"], default=None,
                   help="risk part, when no move is under delta (default least-risky)")
    p.add_argument("--route-weight", type=float, default=None, help="route part's weight")
    p.add_argument("--size", type=int, required=True, help="square grid side")
    p.add_argument("--obstacles", type=int, required=True, help="obstacles per layout")
    p.add_argument("--fault", required=True,
                   help="nominal fault model, Bernoulli faults only (e.g. sensor-miss=0.001,"
                        "wind=0.01)")
    p.add_argument("--event", default="collision",
                   help=f"the failure: {', '.join(e.value for e in FailureEvent)}")
    p.add_argument("--episodes", type=int, default=20000,
                   help="budget: episodes in all, adaptation included (default 20000)")
    p.add_argument("--proposal", default=None,
                   help="fixed proposal rates instead of adapting (e.g. sensor-miss=0.05; "
                        "the nominal rates give plain Monte Carlo)")
    p.add_argument("--confidence", type=float, default=0.95, help="default 0.95")
    p.add_argument("--min-ess", type=float, default=30.0,
                   help="fewest effective failures for a bound (default 30)")
    p.add_argument("--seed", type=int, default=0, help="seed of layouts and draws")
    p.add_argument("--max-steps", type=int, default=DEFAULT_MAX_STEPS,
                   help=f"step limit per episode (default {DEFAULT_MAX_STEPS})")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.set_defaults(run=run)


def _setting(args: argparse.Namespace) -> Setting:
    limits.check_side(args.size)
    limits.check_seed(args.seed)
    limits.check_int(args.max_steps, "--max-steps", 1, limits.MAX_STEPS)
    limits.check_int(args.obstacles, "--obstacles", 0, args.size * args.size - 2)
    if args.episodes < 1:
        raise InputError(f"--episodes {args.episodes}: the budget must be at least 1")
    limits.check_int(args.episodes, "--episodes", 1, limits.MAX_EPISODES)
    faults = parse_faults(args.fault, "--fault")
    event_models(faults)  # refuses what cannot be weighted before anything flies
    event = FailureEvent.parse(args.event)
    shield = args.shield
    risk = build_risk(shield, args.assume, args.risk_delta, args.risk_fallback)
    navigator = build_navigator(args.navigator, shield, risk,
                                build_route(shield, args.route_weight))
    return Setting(navigator, args.size, args.obstacles, faults, event, args.max_steps)


def _proposal(spec: str | None) -> dict[str, float] | None:
    if spec is None:
        return None
    from assure.shield.faults import describe_faults

    return describe_faults(parse_faults(spec, "--proposal"))


def run(args: argparse.Namespace) -> int:
    setting = _setting(args)
    opts = RareOptions(args.episodes, args.confidence, min_ess=args.min_ess,
                       proposal=_proposal(args.proposal))
    result = estimate_rare(setting, opts, seed=args.seed)
    out = result.to_dict() | {"navigator": args.navigator, "shield": str(args.shield),
                              "size": args.size, "n_obstacles": args.obstacles,
                              "seed": args.seed}
    print(strict_json.dumps(out, sort_keys=True) if args.json else text(result))
    if result.degenerate:
        print(f"assure: error: estimate: no bound: {result.degenerate}", file=sys.stderr)
        return 1
    return 0


def text(r: RareEstimate) -> str:
    """The estimate in a few lines."""
    parts = sorted(r.proposal["components"], key=lambda c: -c["weight"])
    rates = "; ".join(", ".join(f"{k}={v:.3g}" for k, v in c["rates"].items())
                      + f" ({c['weight']:.0%})" for c in parts[:3])
    nominal = ", ".join(f"{k}={v:g}" for k, v in r.nominal.items())
    se = f"{r.std_error:.2g}" if math.isfinite(r.std_error) else "undefined"
    lines = [f"P({r.event}) = {r.estimate:.3g} (std error {se})"]
    if r.interval:
        lines.append(f"  {r.confidence:.0%} CLT interval [{r.interval[0]:.3g}, "
                     f"{r.interval[1]:.3g}], one-sided upper bound {r.upper:.3g}")
    lines += [f"  ESS {r.ess:.1f} of {r.failures} failures in {r.episodes} episodes "
              f"(+{r.adapt_episodes} adapting); mean weight {r.weight_mean:.3f}",
              f"  proposal: {len(parts)} component(s) over nominal {nominal}; "
              f"largest {rates}"]
    if r.degenerate is None:
        lines.append(f"  one episode here is worth {r.mc_episodes_per_episode:.3g} plain "
                     "Monte-Carlo episodes")
    return "\n".join(lines)
