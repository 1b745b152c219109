# Training-speed probe: one lesson (32x32/256, 1.5M steps) with the polish curriculum's
# hyper-parameters, network and rule (scenarios/curriculum-polish.yaml). docs/benchmarks.md:
#   assure train --algo ppo-lstm --memory 16 --curriculum benchmarks/curricula/speed-32-256.yaml \
#                --out /tmp/speed --seed 0 --eval-episodes 0 --no-progress --force
# steps/s = the manifest's total_steps / training_wall_time_s.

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
  - {size: [32, 32], n_obstacles: 256, steps: 1500000, max_steps: 1000}
