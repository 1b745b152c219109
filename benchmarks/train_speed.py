"""Training throughput: assure's PPO-LSTM against plain sb3-contrib RecurrentPPO, in one run.

Ours: WindowedRecurrentPPO (truncated BPTT, L = 8) on the GridBatch VecEnv with the
curriculum's n_envs. Theirs: RecurrentPPO on a DummyVecEnv of 8 gymnasium DroneGridEnv
(each wrapped in Monitor, as SB3 users do). Same network and hyper-parameters otherwise
(scenarios/curriculum.yaml), one torch thread, 16x16 with 8 obstacles. Target: ratio >= 3.
Also times plain PPO (MLP) on the GridBatch VecEnv.

    .venv/bin/python benchmarks/train_speed.py [--steps 40000] [--baseline-steps 12000]
"""

from __future__ import annotations

import argparse
import time

import torch
from sb3_contrib import RecurrentPPO
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv

from assure.training.config import load_curriculum
from assure.training.loop import TrainOptions, build_model
from assure.training.policy import policy_kwargs
from assure.world.env import DroneGridEnv
from assure.world.vecenv import GridVecEnv

SIZE, K, MAX_STEPS = (16, 16), 8, 400


def steps_per_s(model, steps: int) -> float:
    model.learn(model.n_steps * model.n_envs)  # warm-up: first rollout, allocation
    start, before = time.perf_counter(), model.num_timesteps
    model.learn(steps, reset_num_timesteps=False)
    return (model.num_timesteps - before) / (time.perf_counter() - start)


def baseline(cur, n_envs: int = 8):
    hp = cur.hyperparameters
    net = {"net_arch": list(cur.network.net_arch), "activation": cur.network.activation,
           "lstm_hidden_size": cur.network.lstm_hidden_size}

    def make(i: int):
        return lambda: Monitor(DroneGridEnv(size=SIZE, n_obstacles=K, max_steps=MAX_STEPS))

    env = DummyVecEnv([make(i) for i in range(n_envs)])
    env.seed(0)
    return RecurrentPPO(
        "MlpLstmPolicy", env, learning_rate=hp.learning_rate, n_steps=hp.n_steps,
        batch_size=hp.batch_size, n_epochs=hp.n_epochs, gamma=hp.gamma,
        gae_lambda=hp.gae_lambda, clip_range=hp.clip_range, ent_coef=hp.ent_coef,
        policy_kwargs=policy_kwargs("ppo-lstm", net), seed=0, device="cpu",
    )


def ours(cur, algo: str, memory: int | None):
    env = GridVecEnv(cur.hyperparameters.n_envs, SIZE, K, seed=0, max_steps=MAX_STEPS)
    return build_model(TrainOptions(algo, cur, memory=memory, seed=0), env)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=40_000, help="timed steps for ours")
    parser.add_argument("--baseline-steps", type=int, default=12_000,
                        help="timed steps for RecurrentPPO on DummyVecEnv")
    args = parser.parse_args()
    torch.set_num_threads(1)
    cur = load_curriculum()
    theirs = steps_per_s(baseline(cur), args.baseline_steps)
    lstm = steps_per_s(ours(cur, "ppo-lstm", 8), args.steps)
    ppo = steps_per_s(ours(cur, "ppo", None), args.steps)
    print(f"RecurrentPPO, DummyVecEnv of 8 gymnasium envs: {theirs:8.0f} steps/s")
    print(f"assure PPO-LSTM-8, GridBatch VecEnv ({cur.hyperparameters.n_envs} envs): "
          f"{lstm:8.0f} steps/s")
    print(f"assure PPO (MLP), GridBatch VecEnv: {ppo:8.0f} steps/s")
    print(f"ratio PPO-LSTM / RecurrentPPO: {lstm / theirs:.1f}x (target >= 3x)")


if __name__ == "__main__":
    main()
