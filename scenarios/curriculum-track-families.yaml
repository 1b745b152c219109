# A third track pass (issue 27, try 11), from try 10's seed 39 (`--init-from
# runs/lstm16-track-256-s39`, itself from try 9's seed 37): seed 39 handed the fallback fewer
# moves on 32x32/256 than the shipped PPO-LSTM-16 but more of the edge-case suite's (mazes
# and wall gaps), so this pass draws half of its 32x32/256 layouts from the eight family
# recipes (a quarter before), at learning rate 5e-5, every episode ending where the RTA's
# stuck monitor would take over.
# `assure train --algo ppo-lstm --memory 16 --curriculum scenarios/curriculum-track-families.yaml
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
  - size: [32, 32]
    n_obstacles: 256
    steps: 6000000
    max_steps: 1000
    stuck_ends: true
    families:
      share: 0.5
      clutter: 96
      recipes:
        - {family: cul-de-sac, params: {depth: [4, 8], width: [3, 5], shape: [U, C], start: [inside, outside]}}
        - {family: pocket, params: {inside: [goal, start], facing: [away, side, toward]}}
        - {family: spiral, params: {rings: [2, 3], outward: [false, true]}}
        - {family: spiral, params: {rings: [2, 3], outward: [false, true]}}
        - {family: maze, params: {loops: [0, 5, 10]}}
        - {family: maze, params: {loops: [0, 5, 10]}}
        - {family: wall-gap, params: {offset: [3, 6], gap: [1, 2]}}
        - {family: corridor, params: {shape: [straight, zigzag, detour], thickness: 7}}
