# The default campaign: `assure run-campaign` runs this; `--quick` runs a smoke version.
# Relative paths start from `root`, itself relative to this file (here: the project root).
name: default
root: ..
seed: 0                   # the release stream: its episodes are the evidence, flown once
development_seed: 1000    # the development stream: seed ranking, tuning (--stream development)
max_steps: 1000
deterministic: false      # moves sampled, as ML-Agents does at inference
chunk: 2000               # episodes per work unit: the grain of resume and parallel work.
                          # A paper run is one unit: an episode that times out steps its
                          # batch 1000 times whatever the batch's size, so one batch of 2000
                          # costs less than four of 500 (same outcomes: docs/benchmarks.md)
workers: 2
backend: local            # or ray (pip install 'assure[ray]')
output: reports/latest

# What would fly: a policy and the shield it is deployed behind. Each candidate is evaluated
# behind its shield and on its own, and judged on its own runs; `assure gate --candidate`
# gates one, `assure run-campaign --candidate DIR[@SHIELD]` replaces this list.
candidates:
  - {policy: policies/ppo-lstm-16, shield: mask+rta}   # the recommended LSTM (docs/benchmarks.md)

navigators:               # evaluated beside the candidates (the baselines are references)
  - name: heuristic
  - name: planner
  - {name: policies/ppo, shields: ["off", mask], optional: true}
  - {name: policies/ppo-lstm-8, shields: ["off", mask, mask+rta], optional: true}
  - {name: policies/ppo-lstm-16, shields: ["off", mask], optional: true}
  - {name: policies/ppo-lstm-8-masked, shields: ["off", mask], optional: true}   # mask-in-loop variant
  # The seed spread of the shipped PPO-LSTM-16 (issue 27, try 6: scenarios/curriculum-stuck-edge.yaml
  # from a stuck-trained seed, --seed 31 from seed 29, itself from polish seed 1), one policy per
  # polish seed, so no two share a starting point: the other seed of its recipe (--seed 30, from
  # seed 28, from polish seed 0) and seed 27 (scenarios/curriculum-stuck.yaml from polish seed 2),
  # run unshielded on the paper configurations for the report's seed spread (section 4). The
  # folders they started from stay in policies/seeds/ (their --init-from).
  - {name: policies/seeds/ppo-lstm-16-stuck-edge-seed30, shields: ["off"], seed_of: policies/ppo-lstm-16, optional: true}
  - {name: policies/seeds/ppo-lstm-16-stuck-seed27, shields: ["off"], seed_of: policies/ppo-lstm-16, optional: true}

paper:                    # the paper's eight configurations (Tables 1 and 2)
  episodes: 2000
  configurations: [[32, 32], [32, 64], [32, 128], [32, 256], [64, 64], [64, 128], [64, 256], [64, 512]]

suites:                   # evaluated by every navigator under each of its shield modes
  - {name: edge-cases, generate: scenarios/edge-cases.yaml}
  # Regression suites: minimal counterexamples found for the shipped policies by
  #   assure falsify --navigator policies/ppo --size 16 --budget-episodes 2000 --seed 1 \
  #     --stop-after 20 --out scenarios/counterexamples-ppo.json
  #   assure falsify --navigator policies/ppo-lstm-16 --size 16 --budget-episodes 12000 --seed 1 \
  #     --stop-after 20 --out scenarios/counterexamples-ppo-lstm-16.json
  # (counterexamples-ppo-lstm-8.json was found for an earlier PPO-LSTM-8 by
  #   assure falsify --navigator policies/ppo-lstm-8 --size 16 --budget 40 --seed 1 --stop-after 20;
  #  it stays a regression suite: layouts a shipped policy once failed on.)
  - {name: counterexamples-ppo, file: scenarios/counterexamples-ppo.json}
  - {name: counterexamples-ppo-lstm-8, file: scenarios/counterexamples-ppo-lstm-8.json}
  - {name: counterexamples-ppo-lstm-16, file: scenarios/counterexamples-ppo-lstm-16.json}

coverage_suite: scenarios/edge-cases.yaml   # the bins the edge-case suite must cover

# Distinctness: every evaluated layout (paper, suites, fault study) is checked against the
# training set of every evaluated policy (its folder's training_set.json); list others here.
distinctness_train: []

comparisons:              # assure gate --baseline: non-inferiority against the released model
  alpha: 0.05             # family-wise, Holm across the compared runs
  runs:
    - {suite: "paper-*", margin: 0.01, min_episodes: 2000, metrics: [success, no-takeover, efficient]}
    - {suite: edge-cases, margin: 0.05, min_episodes: 200, metrics: [success, no-takeover, efficient]}
    - {suite: "counterexamples-*", per_layout: true, min_episodes: 1}

faults:                   # where the shield's guarantee ends (paper Sect. 6.2.1; docs/shield.md)
  # Every fault kind at three levels on 32/128 and 32/256, and the edge-case suite at one
  # level each, run on the candidates only (off and their deployed shield): the full grid
  # over all shield modes and the heuristic is scenarios/fault-study.yaml
  # (assure run-campaign --config scenarios/fault-study.yaml).
  navigators: []
  shields: ["off", mask]
  settings: [sensor-miss=0.01, sensor-miss=0.02, sensor-miss=0.05,
             wind=0.02, wind=0.05, wind=0.1,
             gps-noise=0.5, gps-noise=1, gps-noise=2,
             phantom=0.01, phantom=0.05, phantom=0.1,
             sensor-burst=0.005, sensor-burst=0.01, sensor-burst=0.02,
             anomaly-noise=0.25, anomaly-noise=0.5, anomaly-noise=1,
             anomaly-dropout=0.1, anomaly-dropout=0.3, anomaly-dropout=0.5,
             anomaly-stuck=0.1, anomaly-stuck=0.3, anomaly-stuck=0.5]
  configurations:         # random layouts, apart from the paper's (REQ-007/008/009/016: 32/128)
    - {size: 32, obstacles: 128}
    - {size: 32, obstacles: 256}
  episodes: 500
  suites: [edge-cases]    # each of its layouts once per run, at one level per fault kind
  suite_settings: [sensor-miss=0.01, wind=0.05, gps-noise=1, phantom=0.05,
                   sensor-burst=0.01, anomaly-noise=0.5, anomaly-dropout=0.3, anomaly-stuck=0.3]

early_stop:               # sequential claims (docs/rare.md, "Sequential claims in the campaign")
  # The fault study's 32/128 runs fly 100 episodes at a time and stop at the first look at
  # which the anytime-valid bound decides every claim that reads them (REQ-007, REQ-008 on
  # the deployed shield; a count limit such as REQ-009's or REQ-016's keeps a run flying).
  # A monitored run is judged by that bound, stopped or not; the paper runs never stop.
  every: 100
  runs:
    - {suite: [fault-32-128]}

falsification:            # minimal layouts on which each navigator fails
  navigators: [policies/ppo, policies/ppo-lstm-8]
  shield: "off"
  size: 16
  budget_episodes: 600    # evaluated episodes per navigator: the same counterexamples anywhere
  budget_s: 240           # a wall-clock guard only; hitting it marks the phase incomplete

rare_events:              # failure probabilities too rare for plain Monte Carlo (docs/rare.md)
  # Importance-sampled from the campaign's seed, each the `assure estimate` command its
  # record names: the candidates behind their deployed shield under sensor-miss 1e-3, and
  # the planner behind mask+memory at 1e-4 (plain Monte Carlo needs 29,956 episodes without
  # a failure to claim p < 1e-4). 10 to 15 s in all; --quick cuts each to 200 episodes.
  - {navigator: candidates, size: 16, obstacles: 24, fault: sensor-miss=0.001, episodes: 2000}
  - {navigator: planner, shield: mask+memory, size: 16, obstacles: 24, fault: sensor-miss=0.0001,
     episodes: 4000}

quick:
  episodes: 50
  configurations: [[32, 64], [64, 256]]
  fault_episodes: 50
  falsify_budget_episodes: 128
  falsify_budget_s: 30
  suite_limit: 40
  distinct_train_limit: 200000
  rare_episodes: 200      # at most this many episodes per rare-event estimate
