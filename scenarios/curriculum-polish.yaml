# The dense curriculum (scenarios/curriculum-dense.yaml) with a longer 32x32/256 lesson and
# a closing lesson on it at a lower learning rate and entropy bonus (ML-Agents, which the
# paper trained with, lowers the rate linearly over a run; this lowers it in one step).
# Hyper-parameters, network and rule otherwise as the dense curriculum; the paper's reward.
# `assure train --curriculum scenarios/curriculum-polish.yaml`.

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
  - {size: [16, 16], n_obstacles: 4,   steps: 1000000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 16,  steps: 1500000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 32,  steps: 2500000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 64,  steps: 3000000, max_steps: 400}
  - {size: [32, 32], n_obstacles: 128, steps: 3500000, max_steps: 1000}
  - {size: [32, 32], n_obstacles: 256, steps: 6000000, max_steps: 1000}
  - {size: [32, 32], n_obstacles: 256, steps: 4000000, max_steps: 1000,
     learning_rate: 1.0e-4, ent_coef: 1.0e-3}
