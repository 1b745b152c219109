# The default campaign: `assure run-campaign` runs this; `--quick` runs a smoke version.
# Relative paths start from `root`, itself relative to this file (here: the project root).
name: default
root: ..
seed: 0
max_steps: 1000
deterministic: false      # moves sampled, as ML-Agents does at inference
chunk: 500                # episodes per work unit: the grain of resume and parallel work
workers: 2
backend: local            # or ray (pip install 'assure[ray]')
output: reports/latest

navigators:
  - name: heuristic
  - name: planner
  - {name: policies/ppo, shields: ["off", mask], optional: true}
  - {name: policies/ppo-lstm-8, shields: ["off", mask, mask+rta], optional: true}
  - {name: policies/ppo-lstm-16, shields: ["off", mask], optional: true}
  - {name: policies/ppo-lstm-8-masked, shields: ["off", mask], optional: true}   # mask-in-loop variant

paper:                    # the paper's eight configurations (Tables 1 and 2)
  episodes: 2000
  configurations: [[32, 32], [32, 64], [32, 128], [32, 256], [64, 64], [64, 128], [64, 256], [64, 512]]

suites:                   # evaluated by every navigator under each of its shield modes
  - {name: edge-cases, generate: scenarios/edge-cases.yaml}
  # Regression suites: minimal counterexamples found for the shipped policies by
  #   assure falsify --navigator policies/ppo --size 16 --budget 30 --seed 1 --stop-after 20 \
  #     --out scenarios/counterexamples-ppo.json
  #   assure falsify --navigator policies/ppo-lstm-8 --size 16 --budget 40 --seed 1 --stop-after 20 \
  #     --out scenarios/counterexamples-ppo-lstm-8.json
  - {name: counterexamples-ppo, file: scenarios/counterexamples-ppo.json}
  - {name: counterexamples-ppo-lstm-8, file: scenarios/counterexamples-ppo-lstm-8.json}

coverage_suite: scenarios/edge-cases.yaml   # the bins the edge-case suite must cover

distinctness_train:       # training sets the test layouts must be distinct from
  - policies/ppo/training_set.json
  - policies/ppo-lstm-8/training_set.json
  - policies/ppo-lstm-16/training_set.json

faults:                   # where the shield's guarantee ends (paper Sect. 6.2.1)
  navigators: [policies/ppo-lstm-8, heuristic]
  shields: ["off", mask]
  settings: [sensor-miss=0.01, sensor-miss=0.05, sensor-miss=0.1, wind=0.05, wind=0.1, wind=0.2,
             gps-noise=1]
  size: 32
  obstacles: 128
  episodes: 500

falsification:            # minimal layouts on which each navigator fails
  navigators: [policies/ppo, policies/ppo-lstm-8]
  shield: "off"
  size: 16
  budget_s: 20

quick:
  episodes: 50
  configurations: [[32, 64], [64, 256]]
  fault_episodes: 50
  falsify_budget_s: 3
  suite_limit: 40
  distinct_train_limit: 200000
