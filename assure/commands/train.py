"""``assure train``: run the incremental curriculum and write a policy folder."""

from __future__ import annotations

import argparse
import shlex
import sys
from typing import Any

from assure import limits
from assure.errors import InputError
from assure.outputs import check_new_folder, replace_folder
from assure.training.config import DEFAULT_CURRICULUM, load_curriculum


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("train", help="train PPO or PPO-LSTM with the incremental curriculum")
    p.add_argument("--algo", choices=("ppo", "ppo-lstm"), help="algorithm (not with --resume)")
    p.add_argument("--memory", type=int, default=None,
                   help="ppo-lstm: BPTT window, the paper's LSTM length (default 8)")
    p.add_argument("--curriculum", default=str(DEFAULT_CURRICULUM), help="curriculum YAML")
    p.add_argument("--out", help="policy folder to write (e.g. policies/ppo); checkpoints go "
                   "to OUT/checkpoint/ as it trains and are removed once it is written")
    p.add_argument("--resume", metavar="DIR", default=None,
                   help="continue the stopped run whose --out was DIR, from its checkpoint "
                   "(its options and command are read from there)")
    p.add_argument("--seed", type=int, default=0, help="seed of the model and layout streams")
    p.add_argument("--budget-scale", type=float, default=1.0,
                   help="multiply every lesson budget (below 1 for quick runs)")
    p.add_argument("--mask-in-loop", action="store_true",
                   help="mask blocked moves out of the policy in rollouts and updates")
    p.add_argument("--init-from", metavar="FOLDER", default=None,
                   help="start from this policy folder's weights (same network) instead of "
                   "random ones; its training layouts stay in the new training set")
    p.add_argument("--time-budget", type=float, default=None,
                   help="wall-clock minutes; each lesson ends by its budget-weighted share")
    p.add_argument("--eval-episodes", type=int, default=200,
                   help="episodes per configuration of the release evaluation (0: none)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--seeds", default=None,
                   help="train several seeds, e.g. 0,1,2: one folder <out>-seed<S> each")
    p.add_argument("--backend", choices=("local", "ray"), default="local",
                   help="with --seeds: where the runs go (a process pool or Ray)")
    p.add_argument("--workers", type=int, default=1, help="with --seeds: runs at once")
    p.add_argument("--force", action="store_true", help="replace an existing --out folder")
    p.set_defaults(run=run)


MAX_MEMORY = 1000
"""Longest BPTT window (the paper's is 8)."""


def _seeds(text: str) -> list[int]:
    try:
        seeds = [int(part) for part in text.split(",") if part.strip()]
    except ValueError:
        raise InputError(f"--seeds {text!r}: give whole numbers separated by commas") from None
    if not seeds or len(set(seeds)) != len(seeds):
        raise InputError(f"--seeds {text!r}: give one or more distinct seeds, e.g. 0,1,2")
    for seed in seeds:
        limits.check_seed(seed, "--seeds")
    return seeds


def _options(args: argparse.Namespace) -> Any:
    from assure.training.loop import TrainOptions

    if args.algo == "ppo" and args.memory is not None:
        raise InputError("--memory: only for --algo ppo-lstm")
    default = 8 if args.memory is None else args.memory
    memory = default if args.algo == "ppo-lstm" else None
    if memory is not None:
        limits.check_int(memory, "--memory", 1, MAX_MEMORY)
    limits.check_int(args.eval_episodes, "--eval-episodes", 0, limits.MAX_EPISODES)
    if args.time_budget is not None:
        limits.check_positive(args.time_budget, "--time-budget", limits.MAX_BUDGET_S / 60)
    limits.check_positive(args.budget_scale, "--budget-scale", limits.MAX_BUDGET_SCALE)
    limits.check_seed(args.seed)
    curriculum = load_curriculum(args.curriculum).scaled(args.budget_scale)
    budget_s = None if args.time_budget is None else args.time_budget * 60.0
    options = TrainOptions(args.algo, curriculum, memory=memory, seed=args.seed,
                           mask_in_loop=args.mask_in_loop, time_budget_s=budget_s,
                           init_from=args.init_from)
    if args.init_from is not None:  # refused now, not after the first lesson's set-up
        from assure.training.loop import network_dict
        from assure.training.warm_start import start_weights

        start_weights(args.init_from, args.algo, network_dict(options))
    return options


class _Bar:
    """A tqdm bar over total env steps, its postfix the lesson and windowed reward."""

    def __init__(self, total: int, enabled: bool) -> None:
        from tqdm import tqdm

        self.bar = tqdm(total=total, unit="step", disable=not enabled, dynamic_ncols=True)

    def __call__(self, status: dict[str, Any]) -> None:
        self.bar.n = min(status["steps"], self.bar.total)
        self.bar.set_postfix_str(
            f"lesson {status['lesson']} {status['lesson_steps']}/{status['target']} "
            f"reward {status['mean_reward']:.3f} success {status['success_rate']:.2f} "
            f"{status['steps_per_s']:.0f} steps/s"
        )

    def close(self) -> None:
        self.bar.close()


def _check_outs(args: argparse.Namespace) -> None:
    """Every policy folder this run writes is new (or --force), before any training."""
    from assure.training.seeds import seed_folder

    outs = [args.out] if args.seeds is None else [
        seed_folder(args.out, s) for s in _seeds(args.seeds)]
    for out in outs:
        check_new_folder(out, "--out", args.force)


def run(args: argparse.Namespace) -> int:
    if args.resume is not None:
        return _resume(args)
    if args.algo is None or args.out is None:
        raise InputError("train: give --algo and --out (or --resume DIR)")
    options = _options(args)
    _check_outs(args)
    if args.seeds is not None:
        return _run_seeds(args, options)
    header = {"options": options.to_meta(), "command": _command(),
              "eval_episodes": args.eval_episodes}
    return _train_and_write(args.out, options, header, None, not args.no_progress)


def _resume(args: argparse.Namespace) -> int:
    from assure.training.checkpoint import read_checkpoint

    if args.algo is not None or args.seeds is not None or args.init_from is not None:
        raise InputError("--resume DIR: the run's options come from its checkpoint; "
                         "give no --algo, --seeds or --init-from")
    ckpt = read_checkpoint(args.resume)
    header = {k: ckpt.meta[k] for k in ("options", "command", "eval_episodes")}
    options = _resumed_options(header, f"{args.resume}/checkpoint/state.json")
    return _train_and_write(args.resume, options, header, ckpt, not args.no_progress)


def _resumed_options(header: dict[str, Any], where: str) -> Any:
    """The options a checkpoint records, held to the limits the command line is (the file
    may have been edited: seed -1, 10^9 evaluation episodes)."""
    from assure.training.loop import TrainOptions

    meta = header["options"]
    try:
        options = TrainOptions.from_meta(meta)
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise InputError(f"{where}: field 'options' cannot be read ({type(exc).__name__}: "
                         f"{exc}); the checkpoint is damaged: start afresh") from None
    except InputError as exc:  # the curriculum it holds: named by its source, not the file
        raise InputError(f"{where}: field 'options' cannot be read ({exc}); the checkpoint "
                         "is damaged: start afresh") from None
    if options.algo not in ("ppo", "ppo-lstm"):
        raise InputError(f"{where}: options.algo {options.algo!r} is not ppo or ppo-lstm")
    for value, what in ((options.seed, "seed"), (options.memory, "memory")):
        if value is not None and (isinstance(value, bool) or not isinstance(value, int)):
            raise InputError(f"{where}: options.{what} {value!r} is not a whole number")
    limits.check_seed(options.seed, f"{where}: options.seed")
    if options.memory is not None:
        limits.check_int(options.memory, f"{where}: options.memory", 1, MAX_MEMORY)
    limits.check_int(header["eval_episodes"], f"{where}: eval_episodes", 0, limits.MAX_EPISODES)
    if options.time_budget_s is not None:
        limits.check_positive(float(options.time_budget_s), f"{where}: options.time_budget_s",
                              limits.MAX_BUDGET_S)
    return options


def _train_and_write(out: str, options: Any, header: dict[str, Any], ckpt: Any,
                     progress: bool) -> int:
    from assure.training.checkpoint import Saver
    from assure.training.loop import train
    from assure.training.policy_folder import write_artifact

    total = sum(lesson.steps for lesson in options.curriculum.lessons)
    bar = _Bar(total, enabled=progress)
    try:
        result = train(options, progress=bar, saver=Saver(out, header), resume=ckpt)
    finally:
        bar.close()
    resumed = None if ckpt is None else {"from_step": int(ckpt.meta["total_steps"]),
                                         "command": _command()}
    # The finished folder is swapped in whole: the checkpoint (and any older policy under
    # --force) goes with the folder it replaces.
    manifest = replace_folder(out, lambda folder: write_artifact(
        folder, result, options, header["command"], header["eval_episodes"], resumed=resumed))
    _print_manifest(out, manifest)
    return 0


def _command() -> str:
    return "assure " + " ".join(shlex.quote(a) for a in sys.argv[1:])


def _run_seeds(args: argparse.Namespace, options: Any) -> int:
    from assure.training.seeds import train_seeds

    limits.check_workers(args.workers)
    done = train_seeds(options, _seeds(args.seeds), args.out, _command(), args.eval_episodes,
                       backend=args.backend, workers=args.workers)
    for run, manifest in sorted(done, key=lambda pair: pair[0].options.seed):
        _print_manifest(run.out, manifest)
    return 0


def _print_manifest(out: str, manifest: dict[str, Any]) -> None:
    print(f"wrote {out}: {manifest['total_steps']} steps in "
          f"{manifest['training_wall_time_s']:.0f} s")
    for lesson in manifest["curriculum"]:
        print(f"  lesson {lesson['lesson']} {lesson['size'][0]}x{lesson['size'][1]}/"
              f"{lesson['n_obstacles']}: {lesson['steps']} steps, ended: {lesson['ended']}")
    for row in manifest["evaluation"]["rows"]:
        print(f"  eval {row['size']}/{row['n_obstacles']}: {row['successes']}/{row['episodes']} "
              f"success, {row['collisions']} collisions")
