"""Evaluator speed: batched GridBatch evaluation against a one-episode-at-a-time gymnasium loop.

    python benchmarks/evaluator_speed.py [--episodes 2000] [--loop-episodes 200]

Both sides run the same heuristic on the same layouts (64x64, 512 obstacles) in this run; the
loop's time per episode is scaled to the batched episode count. Also times the planner over
the batched episodes (target: under 60 s). Targets: batched >= 20x the loop.
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from assure.evaluation.runner import run_batch
from assure.navigators.heuristic import HeuristicNavigator
from assure.navigators.planner import PlannerNavigator
from assure.world.env import DroneGridEnv
from assure.world.gridbatch import View
from assure.world.sampling import sample_layouts


def loop_heuristic(layouts, n: int, seed: int) -> tuple[float, int]:
    """A plain gymnasium loop: one env, one episode at a time, one move per call."""
    nav, rng = HeuristicNavigator(), np.random.default_rng(seed)
    env = DroneGridEnv(size=layouts.size, layouts=layouts.layouts()[:n])
    successes, start = 0, time.perf_counter()
    for _ in range(n):
        obs, info = env.reset()
        done = False
        while not done:
            world = env.unwrapped._world
            view = View(obs[None], world.pos.copy(), world.goal.copy(), world.size)
            action, _ = nav.predict(view, None, False, rng)
            obs, _, term, trunc, info = env.step(int(action[0]))
            done = term or trunc
        successes += info["is_success"]
    return time.perf_counter() - start, successes


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--episodes", type=int, default=2000)
    parser.add_argument("--loop-episodes", type=int, default=200)
    args = parser.parse_args()
    layouts = sample_layouts((64, 64), 512, args.episodes, seed=0)
    t0 = time.perf_counter()
    cols = run_batch(HeuristicNavigator(), layouts, seed=0)
    batched = time.perf_counter() - t0
    loop, loop_ok = loop_heuristic(layouts, args.loop_episodes, seed=0)
    loop_scaled = loop * args.episodes / args.loop_episodes
    t0 = time.perf_counter()
    planner = run_batch(PlannerNavigator(), layouts, seed=0)
    planner_s = time.perf_counter() - t0
    print(f"heuristic, 64/512, {args.episodes} episodes batched: {batched:.2f} s "
          f"({(cols['outcome'] == 'success').sum()} successes)")
    print(f"heuristic, gymnasium loop, {args.loop_episodes} episodes: {loop:.2f} s "
          f"({loop_ok} successes) -> {loop_scaled:.1f} s per {args.episodes}")
    print(f"speed-up batched / loop: {loop_scaled / batched:.1f}x (target >= 20x)")
    print(f"planner, 64/512, {args.episodes} episodes batched: {planner_s:.2f} s "
          f"({(planner['outcome'] == 'success').sum()} successes, target < 60 s)")


if __name__ == "__main__":
    main()
