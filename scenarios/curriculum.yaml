# The incremental curriculum (Hodge et al. 2020, Sect. 3.5) and the paper's hyper-parameters.
# `assure train --curriculum FILE` reads this; `--budget-scale F` multiplies every step count.
#
# Lessons run in order; weights carry over. Each runs `steps`, then is extended by
# `rule.increment` steps at a time while the windowed mean final reward is still rising,
# up to `rule.cap` times its budget; it ends early once stable (rule below).
# `max_steps` is the episode step limit during that lesson's training.

hyperparameters:        # the paper's Appendix, plus ML-Agents-like batching
  learning_rate: 3.0e-4
  ent_coef: 2.5e-3      # beta
  gamma: 0.99
  gae_lambda: 0.95      # lambda
  clip_range: 0.2       # epsilon
  n_epochs: 3
  n_envs: 64
  n_steps: 128          # per env per rollout: 8192 transitions per update
  batch_size: 1024

network:
  net_arch: [64, 64]    # 2 hidden layers of 64 units
  activation: tanh
  lstm_hidden_size: 64  # PPO-LSTM only: the LSTM between the input and the hidden layers

rule:
  window_steps: 10000   # mean final reward averaged over windows of 10,000 steps
  compare_windows: 10   # "still rising": mean of the last 10 windows vs the 10 before
  min_rise: 0.01        # ... by more than this
  increment: 0.1        # extension, as a fraction of the lesson's budget (paper: 0.5M after 5M)
  cap: 1.5              # a lesson runs at most cap x its budget
  stable_windows: 30    # early end: the last 30 windows ...
  stable_band: 0.02     # ... all within this of their mean reward,
  stable_success: 0.98  # ... mean success rate at least this,
  min_fraction: 0.75    # ... and at least three quarters of the budget spent

# Budgets lean on the later, denser lessons, where the LSTM needs them (the paper: the
# larger the memory, the longer it takes to settle).
lessons:
  - {size: [16, 16], n_obstacles: 1,  steps: 750000,  max_steps: 400}
  - {size: [16, 16], n_obstacles: 4,  steps: 750000,  max_steps: 400}
  - {size: [16, 16], n_obstacles: 8,  steps: 1000000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 16, steps: 2000000, max_steps: 400}
  - {size: [16, 16], n_obstacles: 32, steps: 5500000, max_steps: 400}
  - {size: [32, 32], n_obstacles: 32, steps: 7000000, max_steps: 1000}
