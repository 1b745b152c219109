# Longer training from a finished policy (issue 27): `assure train --init-from FOLDER` starts
# from its weights (the shipped PPO-LSTM-16 was trained on scenarios/curriculum-polish.yaml)
# and these two lessons continue it on 32x32/256, the hardest paper column, at the polish
# curriculum's closing settings. The first mixes in a few scenario-family layouts (5%, with
# clutter, as the families curriculum's last lesson had 10%): the polish lessons made the
# escapes from dead ends worse (docs/benchmarks.md), and from scratch the families took most
# of a lesson's steps; the second lowers the learning rate once more on clutter alone.
# Hyper-parameters and network as the polish curriculum (they must match the folder's);
# the paper's reward.
# `assure train --algo ppo-lstm --memory 16 --curriculum scenarios/curriculum-continue.yaml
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
    steps: 3000000
    max_steps: 1000
    families:
      share: 0.05
      clutter: 96
      recipes:
        - {family: cul-de-sac, params: {depth: [3, 5, 7, 9], width: [3, 5], shape: [U, C], start: [inside, outside]}}
        - {family: cul-de-sac, params: {depth: 6, width: 5, variant: nested, start: [inside, outside]}}
        - {family: cul-de-sac, params: {depth: 4, width: 3, variant: double, start: [inside, outside]}}
        - {family: pocket, params: {inside: [goal, start], facing: [away, side, toward]}}
        - {family: spiral, params: {rings: [2, 3], outward: [false, true]}}
  - {size: [32, 32], n_obstacles: 256, steps: 2000000, max_steps: 1000,
     learning_rate: 5.0e-5}
