# Fine-tuning with the stuck monitor in the loop (issue 27): `assure train --init-from
# FOLDER` starts from a finished policy's weights (the shipped PPO-LSTM-16, trained on
# scenarios/curriculum-polish.yaml) and every lesson here ends an episode, as a failure,
# at the step the RTA's stuck monitor (default options: 24 steps without a new best
# distance to the goal, or a cell visited more than 3 times) would hand control to the
# fallback (assure.training.stuck). The reward constants stay the paper's; the +1 of
# arriving is lost when the drone dithers, so the policy learns to fly without the
# moves that make the fallback fly. Dense clutter first (32x32/256, the column where the
# fallback flies 16% of the moves), with a few dead ends mixed in (cul-de-sacs, pockets,
# spirals: where the edge-case suite's fallback share comes from), then 16x16/64 with
# more of them, then 32x32/256 once more at half the rate. Hyper-parameters and network
# as the polish curriculum (they must match the folder's).
# `assure train --algo ppo-lstm --memory 16 --curriculum scenarios/curriculum-stuck.yaml
#  --init-from policies/ppo-lstm-16`.

hyperparameters:
  learning_rate: 1.0e-4
  ent_coef: 1.0e-3
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  n_epochs: 3
  n_envs: 64
  n_steps: 128
  batch_size: 1024

network:
  net_arch: [64, 64]
  activation: tanh
  lstm_hidden_size: 64

rule:
  window_steps: 10000
  compare_windows: 10
  min_rise: 0.01
  increment: 0.1
  cap: 1.5
  stable_windows: 30
  stable_band: 0.02
  stable_success: 0.98
  min_fraction: 0.75

lessons:
  - size: [32, 32]
    n_obstacles: 256
    steps: 16000000
    max_steps: 1000
    stuck_ends: true
    families:
      share: 0.1
      clutter: 96
      recipes:
        - {family: cul-de-sac, params: {depth: [3, 5, 7, 9], width: [3, 5], shape: [U, C], start: [inside, outside]}}
        - {family: pocket, params: {inside: [goal, start], facing: [away, side, toward]}}
        - {family: spiral, params: {rings: [2, 3], outward: [false, true]}}
  - size: [16, 16]
    n_obstacles: 64
    steps: 4000000
    max_steps: 400
    stuck_ends: true
    families:
      share: 0.2
      clutter: 24
      recipes:
        - {family: cul-de-sac, params: {depth: [3, 5, 7], width: [3, 5], shape: [U, C], start: [inside, outside]}}
        - {family: pocket, params: {inside: [goal, start], facing: [away, side, toward]}}
  - {size: [32, 32], n_obstacles: 256, steps: 8000000, max_steps: 1000, stuck_ends: true,
     learning_rate: 5.0e-5}
