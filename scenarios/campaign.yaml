# The default campaign: `assure run-campaign` runs this.
# Relative paths start from `root`, itself relative to this file.
name: default
root: ..
seed: 0
max_steps: 1000
deterministic: false      # moves sampled, as ML-Agents does at inference
chunk: 500                # episodes per work unit (resume and parallel grain)
workers: 2
backend: local
output: reports/latest

navigators:
  - name: heuristic
  - name: planner
  - {name: policies/ppo, shields: ["off", mask], optional: true}
  - {name: policies/ppo-lstm-8, shields: ["off", mask, mask+rta], optional: true}
  - {name: policies/ppo-lstm-16, shields: ["off", mask], optional: true}

paper:                    # the paper's eight configurations (Tables 1 and 2)
  episodes: 2000
  configurations: [[32, 32], [32, 64], [32, 128], [32, 256], [64, 64], [64, 128], [64, 256], [64, 512]]

quick:
  episodes: 50
  configurations: [[32, 64], [64, 256]]
  fault_episodes: 50
  falsify_budget_s: 3
  suite_limit: 40
