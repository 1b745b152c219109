# The polish curriculum (scenarios/curriculum-polish.yaml) with every lesson twice as long:
# 43M steps from scratch (issue 27, try 13: longer training, which the polish runs of 21.5M
# never had). Hyper-parameters, network, rule and the paper's reward as the polish curriculum.
# `assure train --algo ppo-lstm --memory 8 --curriculum scenarios/curriculum-polish-long.yaml`.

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
  - {size: [16, 16], n_obstacles: 4,   steps: 2000000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 16,  steps: 3000000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 32,  steps: 5000000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 64,  steps: 6000000, max_steps: 400}
  - {size: [32, 32], n_obstacles: 128, steps: 7000000, max_steps: 1000}
  - {size: [32, 32], n_obstacles: 256, steps: 12000000, max_steps: 1000}
  - {size: [32, 32], n_obstacles: 256, steps: 8000000, max_steps: 1000,
     learning_rate: 1.0e-4, ent_coef: 1.0e-3}
