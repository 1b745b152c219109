# The polish curriculum (scenarios/curriculum-polish.yaml) with a wider LSTM: 128 hidden
# units instead of 64 (issue 27: the wide LSTM's escapes, scenarios/curriculum-dense-wide.yaml,
# with the polish lessons' clutter). Everything else as the polish curriculum; the paper's
# reward and observation.
# `assure train --algo ppo-lstm --memory 16 --curriculum scenarios/curriculum-polish-wide.yaml`.

hyperparameters:
  learning_rate: 3.0e-4
  ent_coef: 2.5e-3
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
  lstm_hidden_size: 128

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
  - {size: [16, 16], n_obstacles: 4,   steps: 1000000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 16,  steps: 1500000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 32,  steps: 2500000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 64,  steps: 3000000, max_steps: 400}
  - {size: [32, 32], n_obstacles: 128, steps: 3500000, max_steps: 1000}
  - {size: [32, 32], n_obstacles: 256, steps: 6000000, max_steps: 1000}
  - {size: [32, 32], n_obstacles: 256, steps: 4000000, max_steps: 1000,
     learning_rate: 1.0e-4, ent_coef: 1.0e-3}
