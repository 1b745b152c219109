# The stuck recipe with the track inputs (issue 27, try 9), from the shipped PPO-LSTM-16
# (`--init-from policies/ppo-lstm-16`): the policy also reads what it remembers of its own
# GPS track, the visits of its four neighbours and the steps since its best distance to the
# goal (assure.training.track; five inputs after the paper's six). The warm start copies
# the shipped weights and gives the new inputs zero weights, so training starts from the
# shipped policy's behaviour exactly. Every episode ends where the RTA's stuck monitor would
# take over (as in curriculum-stuck-edge.yaml); a 64x64 lesson keeps the large grids (try 8).
# A policy trained on this ships under a name of its own, never as ppo-lstm-16.
# `assure train --algo ppo-lstm --memory 16 --curriculum scenarios/curriculum-track.yaml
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
    steps: 12000000
    max_steps: 1000
    stuck_ends: true
    families:
      share: 0.25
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
  - size: [16, 16]
    n_obstacles: 64
    steps: 3000000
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
  - {size: [64, 64], n_obstacles: 512, steps: 4000000, max_steps: 1000, stuck_ends: true,
     learning_rate: 5.0e-5}
  - {size: [32, 32], n_obstacles: 256, steps: 6000000, max_steps: 1000, stuck_ends: true,
     learning_rate: 5.0e-5}
