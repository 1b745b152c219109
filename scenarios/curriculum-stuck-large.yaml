# A third stuck pass that keeps the large grids (issue 27, try 8), from the shipped
# PPO-LSTM-16 (`--init-from policies/ppo-lstm-16`, trained on curriculum-stuck.yaml and then
# curriculum-stuck-edge.yaml): try 7 ran curriculum-stuck-edge.yaml a third time and the
# fallback's takeovers on the 64x64 grids rose tenfold, so a 64x64 lesson (the paper's
# densest large grid, 512 obstacles) sits between two 32x32 ones, all at a lower learning
# rate and every episode ending where the RTA's stuck monitor would take over.
# Reward constants, hyper-parameters and network as curriculum-stuck.yaml.
# `assure train --algo ppo-lstm --memory 16 --curriculum scenarios/curriculum-stuck-large.yaml
#  --init-from policies/ppo-lstm-16`.

hyperparameters:
  learning_rate: 5.0e-5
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
    steps: 6000000
    max_steps: 1000
    stuck_ends: true
    families:
      share: 0.25
      clutter: 96
      recipes:
        - {family: cul-de-sac, params: {depth: [4, 8], width: [3, 5], shape: [U, C], start: [inside, outside]}}
        - {family: pocket, params: {inside: [goal, start], facing: [away, side, toward]}}
        - {family: spiral, params: {rings: [2, 3], outward: [false, true]}}
        - {family: maze, params: {loops: [0, 5, 10]}}
        - {family: wall-gap, params: {offset: [3, 6], gap: [1, 2]}}
  - {size: [64, 64], n_obstacles: 512, steps: 4000000, max_steps: 1000, stuck_ends: true}
  - {size: [32, 32], n_obstacles: 256, steps: 6000000, max_steps: 1000, stuck_ends: true,
     learning_rate: 3.0e-5}
