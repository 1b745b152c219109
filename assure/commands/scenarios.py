"""``assure scenarios generate|coverage`` and ``assure falsify``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

from assure import limits, strict_json
from assure.commands.shield_args import add_shield_argument
from assure.errors import InputError
from assure.fileio import atomic_write_json
from assure.outputs import CreatedGuard, check_dir_target, check_file_target
from assure.world.actions import DEFAULT_MAX_STEPS
from assure.world.suite import load_suite, save_suite

if TYPE_CHECKING:
    from assure.scenarios.falsify import FalsifyOptions

DEFAULT_BUDGET_EPISODES = 2000
"""Episodes ``assure falsify`` spends unless told: about a minute for a learned policy on a
16 x 16 grid on a busy two-core machine."""


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("scenarios", help="edge-case scenario suites and their coverage")
    inner = p.add_subparsers(dest="scenarios_command", required=True, metavar="ACTION")
    gen = inner.add_parser("generate", help="write the layouts a suite YAML defines")
    gen.add_argument("--suite", required=True, help="suite YAML, e.g. scenarios/edge-cases.yaml")
    gen.add_argument("--out", required=True, help="layout suite to write (.json or .jsonl; "
                     "never the suite YAML)")
    gen.set_defaults(run=run_generate)
    cov = inner.add_parser("coverage", help="situation coverage of a layout suite")
    cov.add_argument("file", help="a layout suite (JSON or JSON Lines)")
    cov.add_argument("--suite", default=None, help="suite YAML declaring the bins (default bins)")
    cov.add_argument("--json", action="store_true", help="print one JSON object")
    cov.add_argument("--fill-gaps", default=None, metavar="OUT",
                     help="also write the suite plus layouts aimed at uncovered bins to OUT "
                     "(a new file: never the suite measured)")
    cov.add_argument("--seed", type=int, default=0, help="seed of --fill-gaps")
    cov.set_defaults(run=run_coverage)
    _register_falsify(sub)


def _register_falsify(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("falsify", help="search for minimal layouts where a navigator fails")
    p.add_argument("--navigator", required=True, help="heuristic, random, planner or a policy dir")
    add_shield_argument(p)
    p.add_argument("--size", type=int, required=True, help="square grid side to search")
    p.add_argument("--budget-episodes", type=int, default=DEFAULT_BUDGET_EPISODES, metavar="N",
                   help="evaluated episodes to spend: the same seed gives the same "
                        f"counterexamples anywhere (default {DEFAULT_BUDGET_EPISODES})")
    p.add_argument("--budget", type=float, default=None, metavar="SECONDS",
                   help="wall-clock guard: a run it stops is marked incomplete (default none)")
    p.add_argument("--out", required=True, help="counterexample suite to write (.json/.jsonl)")
    p.add_argument("--seed", type=int, default=0, help="seed of the search")
    p.add_argument("--stochastic", action="store_true",
                   help="sample the navigator's moves (default: its most probable move)")
    p.add_argument("--repeats", type=int, default=None,
                   help="rollouts per layout (default 1, or 4 with --stochastic)")
    p.add_argument("--max-steps", type=int, default=DEFAULT_MAX_STEPS,
                   help=f"step limit per episode (default {DEFAULT_MAX_STEPS})")
    p.add_argument("--stop-after", type=int, default=None, metavar="N",
                   help="end early once N distinct minimal counterexamples are found")
    p.add_argument("--summary", default=None, help="also write the run summary (JSON) here")
    p.add_argument("--pictures", default=None, help="draw each counterexample (PNG) in this folder")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(run=run_falsify)


def run_generate(args: argparse.Namespace) -> int:
    from assure.scenarios import generate_suite

    check_file_target(args.out, "--out", inputs=[args.suite])
    layouts = generate_suite(args.suite)
    path = save_suite(args.out, layouts)
    families = sorted({lay.tags[0] for lay in layouts if lay.tags})
    print(f"wrote {len(layouts)} layouts ({', '.join(families)}) to {path}")
    return 0


def run_coverage(args: argparse.Namespace) -> int:
    from assure.scenarios import coverage_report, fill_gaps

    check_file_target(args.fill_gaps, "--fill-gaps", inputs=[args.file, args.suite])
    limits.check_seed(args.seed)
    layouts = load_suite(args.file)
    report = coverage_report(layouts, args.suite)
    added = []
    if args.fill_gaps:
        if args.suite is None:
            raise InputError("--fill-gaps: needs --suite YAML (the bins and families to aim with)")
        added = fill_gaps(layouts, args.suite, seed=args.seed)
        save_suite(args.fill_gaps, [*layouts, *added])
        report = coverage_report([*layouts, *added], args.suite)
    if args.json:
        out = report.to_dict()
        if args.fill_gaps:
            out["filled"] = len(added)
        print(strict_json.dumps(out, indent=2))
        return 0
    print(f"{report.n_layouts} layouts, {len(report.covered)}/{len(report.counts)} bins covered "
          f"({report.percent:.1f}%)")
    for label, count in report.counts.items():
        print(f"  {'x' if count else ' '} {label:<36} {count}")
    if args.fill_gaps:
        print(f"added {len(added)} gap-filling layouts; wrote {args.fill_gaps}")
    if report.uncovered:
        print("uncovered: " + "; ".join(report.uncovered))
    return 0


def run_falsify(args: argparse.Namespace) -> int:
    from assure.evaluation.build import build_navigator
    from assure.scenarios import falsify, save_pictures

    _check_falsify_args(args)
    opts = _falsify_options(args)
    navigator = build_navigator(args.navigator, args.shield)
    _one_torch_thread()
    result = falsify(navigator, args.size, args.budget, seed=args.seed, options=opts,
                     budget_episodes=args.budget_episodes)
    summary = {**result.to_dict(), "shield": str(args.shield), "suite": str(args.out)}
    with CreatedGuard(args.out, args.summary, args.pictures):
        save_suite(args.out, result.counterexamples)
        if args.summary:
            atomic_write_json(args.summary, summary)
        if args.pictures:
            save_pictures(result.counterexamples, args.pictures)
    if args.json:
        shown = {k: v for k, v in summary.items() if k != "counterexamples"}
        print(strict_json.dumps(shown, indent=2))
        return 0
    small = result.smallest
    print(f"{navigator.name}: {len(result.counterexamples)} distinct minimal counterexamples "
          f"({result.n_failures} failing layouts, {result.episodes} episodes, "
          f"{result.elapsed_s:.1f} s); wrote {args.out}")
    if not result.complete:
        print(f"incomplete: the --budget of {args.budget:g} s ended the search before its "
              f"{args.budget_episodes} episodes; another machine may find other layouts")
    if small is not None:
        from assure.scenarios.pictures import render_text

        print(f"smallest: {small.size[0]}x{small.size[1]}, {len(small.obstacles)} obstacles, "
              f"{' '.join(small.tags[2:4])}")
        print(render_text(small), end="")
    return 0


def _falsify_options(args: argparse.Namespace) -> FalsifyOptions:
    """The search options of ``assure falsify``, every number checked before any work."""
    from assure.scenarios.falsify import FalsifyOptions, check_request

    repeats = args.repeats or (4 if args.stochastic else 1)
    opts = FalsifyOptions(deterministic=not args.stochastic, repeats=repeats,
                          max_steps=args.max_steps, max_counterexamples=args.stop_after)
    check_request(args.size, args.budget, args.budget_episodes, opts,
                  {"size": "--size", "budget_s": "--budget",
                   "budget_episodes": "--budget-episodes"})
    return opts


def _one_torch_thread() -> None:
    """A learned policy steps small batches: one torch thread is many times faster than a
    pool contending for a busy machine (as the campaign's backends also do)."""
    torch = sys.modules.get("torch")
    if torch is not None:
        torch.set_num_threads(1)


def _check_falsify_args(args: argparse.Namespace) -> None:
    """Every argument and output path, before the search spends its budget."""
    if args.repeats is not None:
        limits.check_int(args.repeats, "--repeats", 1, 1000)
    if args.stop_after is not None:
        limits.check_int(args.stop_after, "--stop-after", 1, limits.MAX_EPISODES)
    limits.check_int(args.max_steps, "--max-steps", 1, limits.MAX_STEPS)
    limits.check_int(args.size, "--size", 3, limits.MAX_GRID_SIDE)
    if args.budget is not None:  # an optional wall-clock guard (the budget is episodes)
        limits.check_positive(args.budget, "--budget", limits.MAX_BUDGET_S)
    limits.check_seed(args.seed)
    check_file_target(args.out, "--out", inputs=[args.navigator])
    check_file_target(args.summary, "--summary", inputs=[args.navigator])
    check_dir_target(args.pictures, "--pictures")
    paths = [Path(p).absolute() for p in (args.out, args.summary) if p]
    if len(set(paths)) != len(paths):
        raise InputError("--summary: is the same file as --out; give two different files")
