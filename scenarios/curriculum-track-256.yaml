# A second pass of the track recipe on 32x32/256 (issue 27, try 10), from try 9's seed 37
# (`--init-from runs/lstm16-track-s37`, itself trained on scenarios/curriculum-track.yaml):
# seed 37 escaped more 32/256 layouts than the shipped PPO-LSTM-16 but handed more of their
# moves to the fallback there (5.55% against 4.53%) while all but never on 64x64, so this
# pass is the first lesson of curriculum-track.yaml again at half its learning rate, every
# episode ending where the RTA's stuck monitor would take over.
# `assure train --algo ppo-lstm --memory 16 --curriculum scenarios/curriculum-track-256.yaml
#  --init-from runs/lstm16-track-s37`.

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
    steps: 8000000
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
