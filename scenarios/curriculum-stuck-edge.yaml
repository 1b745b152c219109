# A second pass of the stuck recipe (issue 27, try 6), from a stuck-trained policy
# (`--init-from policies/ppo-lstm-16`, itself trained on scenarios/curriculum-stuck.yaml):
# every lesson ends an episode at the step the RTA's stuck monitor would take over, as in
# curriculum-stuck.yaml, but with more scenario-family layouts and more families. The
# fallback flies about a fifth of the edge-case suite's moves for that policy, in mazes,
# wall gaps and corridors as well as in the dead ends, so those families join the mix
# (spirals and mazes listed twice: a recipe's weight is its share of the list).
# Reward constants, hyper-parameters and network as curriculum-stuck.yaml.
# `assure train --algo ppo-lstm --memory 16 --curriculum scenarios/curriculum-stuck-edge.yaml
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
    steps: 4000000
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
  - {size: [32, 32], n_obstacles: 256, steps: 8000000, max_steps: 1000, stuck_ends: true,
     learning_rate: 5.0e-5}
