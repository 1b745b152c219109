"""The training loop: PPO or PPO-LSTM on the GridBatch VecEnv through the curriculum's lessons.

Reads top to bottom: build the VecEnv and the model, then for each lesson switch the
VecEnv's layout stream and let SB3 learn until the curriculum rule ends the lesson.
Weights carry over from lesson to lesson.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np
import torch as th
from stable_baselines3 import PPO
from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import VecEnv

from assure.errors import InputError
from assure.training.bptt import WindowedRecurrentPPO
from assure.training.checkpoint import Checkpoint, Saver, restore_model
from assure.training.config import Curriculum, Lesson, parse_curriculum
from assure.training.curriculum import END, EXTEND, decide
from assure.training.log import TrainingLog
from assure.training.masking import MaskedActorCriticPolicy, MaskedRecurrentActorCriticPolicy
from assure.training.policy import policy_kwargs
from assure.training.stuck import StuckEndsVecEnv
from assure.world.vecenv import GridVecEnv

VecEnv.register(GridVecEnv)  # SB3 checks isinstance(env, VecEnv); see assure.world.vecenv


@dataclass(frozen=True)
class TrainOptions:
    """One training run."""

    algo: str
    """ppo (MLP) or ppo-lstm (LSTM + MLP, truncated BPTT)."""
    curriculum: Curriculum
    """Lessons, rule, hyper-parameters, network."""
    memory: int | None = None
    """BPTT window L for ppo-lstm (the paper's LSTM length 8 or 16)."""
    seed: int = 0
    """Seed of the model and (through lesson_seed) of every lesson's layout stream."""
    mask_in_loop: bool = False
    """Mask blocked moves out of the distribution in rollouts and updates (a variant)."""
    time_budget_s: float | None = None
    """Wall-clock budget: lesson i must end by its budget-weighted share of it (reason
    "time"), so a run on a loaded machine still finishes when planned."""
    init_from: str | None = None
    """A policy folder whose weights the run starts from (assure.training.warm_start)."""

    def to_meta(self) -> dict[str, Any]:
        """The options as a checkpoint keeps them (JSON)."""
        return {"algo": self.algo, "memory": self.memory, "seed": self.seed,
                "mask_in_loop": self.mask_in_loop, "time_budget_s": self.time_budget_s,
                "init_from": self.init_from, "curriculum": self.curriculum.to_dict(),
                "curriculum_source": self.curriculum.source}

    @classmethod
    def from_meta(cls, meta: dict[str, Any]) -> TrainOptions:
        curriculum = parse_curriculum(meta["curriculum"], meta["curriculum_source"])
        return cls(meta["algo"], curriculum, memory=meta["memory"], seed=meta["seed"],
                   mask_in_loop=meta["mask_in_loop"], time_budget_s=meta["time_budget_s"],
                   init_from=meta.get("init_from"))


@dataclass
class TrainResult:
    """What a run produced (the artifact writer turns it into files)."""

    model: BaseAlgorithm
    log: TrainingLog
    env: GridVecEnv
    wall_time_s: float
    lessons: list[dict[str, Any]]


Progress = Callable[[dict[str, Any]], None]


def lesson_seed(seed: int, lesson: int) -> int:
    """Seed of a lesson's layout stream: far from small test seeds, fixed by (seed, lesson)."""
    return int(np.random.SeedSequence([seed, lesson, 0x7A1]).generate_state(1)[0])


def family_seed(seed: int, lesson: int) -> int:
    """Seed of a lesson's family stream: its own, so it never repeats the random stream's."""
    return int(np.random.SeedSequence([seed, lesson, 0xFA5]).generate_state(1)[0])


def family_stream(lesson: Lesson, seed: int, index: int) -> Any:
    """The lesson's FamilyStream, or None when it draws random layouts only."""
    mix = lesson.families
    if mix is None:
        return None
    from assure.scenarios.stream import FamilyStream

    return FamilyStream(lesson.size, mix.recipes, mix.clutter, family_seed(seed, index))


def set_lesson(env: GridVecEnv, lesson: Lesson, seed: int, index: int) -> np.ndarray:
    """Point the VecEnv at lesson ``index``'s layout streams; returns the fresh obs."""
    share = lesson.families.share if lesson.families is not None else 0.0
    obs = env.set_lesson(lesson.size, lesson.n_obstacles, lesson_seed(seed, index),
                         lesson.max_steps, family=family_stream(lesson, seed, index), share=share)
    _stuck_flag(env, lesson)
    return obs


def _stuck_flag(env: GridVecEnv, lesson: Lesson) -> None:
    """Whether the stuck monitor ends episodes in this lesson (only a StuckEndsVecEnv)."""
    if isinstance(env, StuckEndsVecEnv):
        env.stuck_ends = lesson.stuck_ends


def build_model(options: TrainOptions, env: GridVecEnv) -> BaseAlgorithm:
    """The SB3 model of ``options``, logging nowhere (the training log is assure's own)."""
    from stable_baselines3.common.logger import Logger

    model = _new_model(options, env)
    # Without a logger of its own, SB3 makes an empty SB3-<date> folder in $TMPDIR per run.
    model.set_logger(Logger(folder=None, output_formats=[]))
    return model


def _new_model(options: TrainOptions, env: GridVecEnv) -> BaseAlgorithm:
    hp = options.curriculum.hyperparameters
    common = dict(
        learning_rate=hp.learning_rate,
        n_steps=hp.n_steps,
        batch_size=hp.batch_size,
        n_epochs=hp.n_epochs,
        gamma=hp.gamma,
        gae_lambda=hp.gae_lambda,
        clip_range=hp.clip_range,
        ent_coef=hp.ent_coef,
        seed=options.seed,
        device="cpu",
        verbose=0,
        policy_kwargs=policy_kwargs(options.algo, network_dict(options)),
    )
    masked = options.mask_in_loop
    if options.algo == "ppo":
        return PPO(MaskedActorCriticPolicy if masked else "MlpPolicy", env, **common)
    if options.algo == "ppo-lstm":
        if not options.memory or options.memory < 1:
            raise InputError(f"--memory {options.memory}: ppo-lstm needs a window of 1 or more")
        policy = MaskedRecurrentActorCriticPolicy if masked else "MlpLstmPolicy"
        return WindowedRecurrentPPO(policy, env, memory=options.memory, **common)
    raise InputError(f"--algo {options.algo!r}: must be ppo or ppo-lstm")


def network_dict(options: TrainOptions) -> dict[str, Any]:
    net = options.curriculum.network
    out: dict[str, Any] = {"net_arch": list(net.net_arch), "activation": net.activation}
    if options.algo == "ppo-lstm":
        out["lstm_hidden_size"] = net.lstm_hidden_size
    if net.inputs:  # absent for the paper's observation, as in every earlier manifest
        out["inputs"] = list(net.inputs)
    return out


class LessonCallback(BaseCallback):
    """Feeds the training log after each rollout and stops the lesson when the rule says."""

    def __init__(self, run: _LessonRun, saver: Saver | None = None) -> None:
        super().__init__()
        self.run = run
        self.saver = saver

    def _on_step(self) -> bool:
        return not self.run.ended

    def _on_rollout_end(self) -> None:
        self.run.after_rollout()
        if self.saver is not None and not self.run.ended:
            self.saver.maybe_save()


class _LessonRun:
    """State of one lesson while SB3 learns: steps, rule target, log rows, progress."""

    def __init__(
        self, index: int, lesson: Lesson, env: GridVecEnv, log: TrainingLog,
        curriculum: Curriculum, progress: Progress | None, t0: float,
    ) -> None:
        self.index, self.lesson, self.env, self.log = index, lesson, env, log
        self.rule = curriculum.rule
        self.start = env.total_steps
        self.target = lesson.steps
        self.ended, self.reason, self.extensions = False, "", 0
        self.progress, self.t0 = progress, t0
        self.deadline = float("inf")

    def after_rollout(self) -> None:
        new_rows = self.log.add(self.env.drain_finished(), self.env.total_steps)
        rows = self.log.lesson_rows(self.index)
        done = self.env.total_steps - self.start
        if new_rows or done >= self.target:
            means = [r["mean_reward"] for r in rows]
            succ = [r["success_rate"] for r in rows]
            verdict = decide(means, succ, done, self.target, self.lesson.steps, self.rule)
            self.target = verdict.target
            self.extensions += verdict.action == EXTEND
            if verdict.action == END:
                self.ended, self.reason = True, verdict.reason
        if not self.ended and time.time() > self.deadline:
            self.ended, self.reason = True, "time"
        if self.progress:
            self.progress(self._status(rows, done))

    def _status(self, rows: list[dict[str, Any]], done: int) -> dict[str, Any]:
        return {
            "lesson": self.index,
            "lesson_steps": done,
            "target": self.target,
            "steps": self.env.total_steps,
            "mean_reward": rows[-1]["mean_reward"] if rows else float("nan"),
            "success_rate": rows[-1]["success_rate"] if rows else float("nan"),
            "steps_per_s": self.env.total_steps / max(time.time() - self.t0, 1e-9),
        }

    def state(self, lesson_wall_s: float) -> dict[str, Any]:
        """Where the lesson stands, for a checkpoint."""
        return {"start": self.start, "target": self.target, "extensions": self.extensions,
                "wall_s": lesson_wall_s}

    def restore(self, state: dict[str, Any]) -> float:
        """Continue from a checkpoint's ``state()``; returns the lesson's wall time so far."""
        self.start, self.target = int(state["start"]), int(state["target"])
        self.extensions = int(state["extensions"])
        return float(state["wall_s"])

    def summary(self, wall: float) -> dict[str, Any]:
        return {
            "lesson": self.index,
            "size": list(self.lesson.size),
            "n_obstacles": self.lesson.n_obstacles,
            "budget": self.lesson.steps,
            "steps": self.env.total_steps - self.start,
            "extensions": self.extensions,
            "ended": self.reason,
            "max_steps": self.lesson.max_steps,
            "start_step": self.start,
            "wall_time_s": round(wall, 1),
            **({"stuck_ends": True} if self.lesson.stuck_ends else {}),
        }


def _switch_lesson(
    model: BaseAlgorithm, env: GridVecEnv, lesson: Lesson, seed: int, index: int
) -> None:
    model._last_obs = set_lesson(env, lesson, seed, index)
    # Every sub-env starts a new episode: the policy zeroes its LSTM state on these.
    model._last_episode_starts = np.ones(env.num_envs, dtype=bool)


def _deadline(options: TrainOptions, index: int, t0: float) -> float:
    """When lesson ``index`` must end: its cumulative, budget-weighted share of the time."""
    if options.time_budget_s is None:
        return float("inf")
    budgets = np.array([ls.steps for ls in options.curriculum.lessons], dtype=float)
    return t0 + options.time_budget_s * budgets[: index + 1].sum() / budgets.sum()


def train(
    options: TrainOptions,
    progress: Progress | None = None,
    saver: Saver | None = None,
    resume: Checkpoint | None = None,
) -> TrainResult:
    """Run the whole curriculum; returns the trained model, its log and its draws.

    ``saver`` checkpoints the run as it goes; ``resume`` continues a checkpointed run from
    where it stood (same options: the checkpoint carries them).
    """
    th.set_num_threads(1)
    cur = options.curriculum
    first_lesson = 0 if resume is None else int(resume.meta["lesson"])
    env = _build_env(options, first_lesson, resume)
    model = build_model(options, env)
    log = TrainingLog(cur.rule.window_steps)
    summaries: list[dict[str, Any]] = []
    elapsed = 0.0
    if resume is not None:
        restore_model(model, resume)
        log.restore(resume.meta["log"])
        summaries, elapsed = list(resume.meta["summaries"]), float(resume.meta["elapsed_s"])
        _fresh_episodes(model, env)
    elif options.init_from is not None:
        from assure.training.warm_start import load_start

        load_start(model, options.init_from, options.algo, network_dict(options))
    t0 = time.time() - elapsed
    for i in range(first_lesson, len(cur.lessons)):
        lesson = cur.lessons[i]
        if i > first_lesson:
            _switch_lesson(model, env, lesson, options.seed, i)
        run = _LessonRun(i, lesson, env, log, cur, progress, t0)
        run.deadline = _deadline(options, i, t0)
        t_lesson = time.time()
        if resume is not None and i == first_lesson and "run" in resume.meta:
            t_lesson -= run.restore(resume.meta["run"])
        else:
            log.start_lesson(i, env.total_steps)
        if saver is not None:
            saver.attach(model, env, log, run, summaries, t0, t_lesson)
        _lesson_settings(model, lesson, cur)
        cap = int(round(lesson.steps * cur.rule.cap)) + cur.hyperparameters.n_envs * 2
        left = max(cap - (env.total_steps - run.start), cur.hyperparameters.n_envs)
        fresh = i == 0 and resume is None
        model.learn(left, callback=LessonCallback(run, saver), reset_num_timesteps=fresh)
        run.reason = run.reason or "cap"
        summary = run.summary(time.time() - t_lesson)
        log.end_lesson(summary)
        summaries.append(summary)
        if saver is not None:
            saver.save_boundary(i + 1)
    return TrainResult(model, log, env, time.time() - t0, summaries)


def _lesson_settings(model: BaseAlgorithm, lesson: Lesson, cur: Curriculum) -> None:
    """The lesson's own learning rate and entropy bonus, or the curriculum's."""
    hp = cur.hyperparameters
    lr = hp.learning_rate if lesson.learning_rate is None else lesson.learning_rate
    if lr != model.learning_rate:
        model.learning_rate = lr
        model._setup_lr_schedule()  # SB3 reads the rate through this schedule each update
    model.ent_coef = hp.ent_coef if lesson.ent_coef is None else lesson.ent_coef


def _build_env(options: TrainOptions, lesson: int, resume: Checkpoint | None) -> GridVecEnv:
    """The VecEnv on lesson ``lesson``'s streams; on resume, with every earlier draw recorded."""
    cur = options.curriculum
    first = cur.lessons[0]
    kind: type = StuckEndsVecEnv if any(ls.stuck_ends for ls in cur.lessons) else GridVecEnv
    if cur.network.inputs:
        from assure.training.track import tracked

        kind = tracked(kind)
    env = kind(
        cur.hyperparameters.n_envs, first.size, first.n_obstacles,
        lesson_seed(options.seed, 0), first.max_steps,
    )
    _stuck_flag(env, first)
    if first.families is not None or lesson > 0:
        # The constructor's first draws were never stepped: record the lessons' own streams.
        env.lessons.clear()
        for j in range(min(lesson, len(cur.lessons) - 1) + 1):
            set_lesson(env, cur.lessons[j], options.seed, j)
    if resume is not None:
        env.restore_draws(resume.meta["draws"])
        env.total_steps = int(resume.meta["total_steps"])
    return env


def _fresh_episodes(model: BaseAlgorithm, env: GridVecEnv) -> None:
    """A resumed run starts every sub-env on a new episode (the freshly built model's LSTM
    state is zero already)."""
    model._last_obs = env.reset()
    model._last_episode_starts = np.ones(env.num_envs, dtype=bool)
