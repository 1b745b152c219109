# A fourth track pass (issue 27, try 12), from try 10's seed 39 (`--init-from
# runs/lstm16-track-256-s39`): try 9's seed 37 had the lowest fallback share on the edge-case
# suite's development copy (20.30%) and try 10's 32x32-only pass raised it (24.73%), while
# try 11's half family layouts on 32x32 cost the 64x64 grids. So this pass runs try 9's last
# three lessons again (16x16 with dead-end families, 64x64/512, 32x32/256), shorter, at
# learning rate 5e-5, every episode ending where the RTA's stuck monitor would take over.
# `assure train --algo ppo-lstm --memory 16 --curriculum scenarios/curriculum-track-mix.yaml
#  --init-from runs/lstm16-track-256-s39`.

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
  inputs: [track]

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
  - size: [16, 16]
    n_obstacles: 64
    steps: 2000000
    max_steps: 400
    stuck_ends: true
    families:
      share: 0.3
      clutter: 24
      recipes:
        - {family: cul-de-sac, params: {depth: [3, 5, 7], width: [3, 5], shape: [U, C], start: [inside, outside]}}
        - {family: pocket, params: {inside: [goal, start], facing: [away, side, toward]}}
        - {family: spiral, params: {rings: [2, 3], outward: [false, true]}}
        - {family: maze, params: {loops: [0, 10]}}
  - {size: [64, 64], n_obstacles: 512, steps: 2000000, max_steps: 1000, stuck_ends: true,
     learning_rate: 5.0e-5}
  - {size: [32, 32], n_obstacles: 256, steps: 2000000, max_steps: 1000, stuck_ends: true,
     learning_rate: 5.0e-5}
