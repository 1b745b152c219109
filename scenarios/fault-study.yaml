# The full fault study (issue 14): every shield mode against every fault kind at three
# levels, 1000 episodes each on 32/128 and on 32/256, and the edge-case suite at one level
# per fault kind, for the candidate policy and the heuristic baseline.
#   assure run-campaign --config scenarios/fault-study.yaml
# The default campaign (scenarios/campaign.yaml) runs the same settings on the deployed
# candidate only (off and its deployed shield).
name: fault-study
root: ..
seed: 0
max_steps: 1000
deterministic: false
chunk: 500
workers: 2
backend: local
output: reports/fault-study

candidates:
  - {policy: policies/ppo-lstm-16, shield: mask+rta}

navigators:
  - name: heuristic
  - name: policies/ppo-lstm-16

suites:
  - {name: edge-cases, generate: scenarios/edge-cases.yaml}


faults:
  navigators: [policies/ppo-lstm-16, heuristic]
  # The risk part flies under a declared disturbance model: the one its default delta was
  # chosen for (docs/shield.md, "Risk"); the injected faults run above and below it.
  shields: ["off", mask, mask+memory, mask+memory+confirm,
            {shield: mask+memory+risk, assume: "wind=0.05,sensor-miss=0.01", risk_delta: 0.06},
            mask+memory+route, mask+memory+route+rta,   # route: docs/shield.md, "Route"
            mask+rta, mask+memory+rta, mask+memory+confirm+rta]
  settings: [sensor-miss=0.01, sensor-miss=0.02, sensor-miss=0.05,
             wind=0.02, wind=0.05, wind=0.1,
             gps-noise=0.5, gps-noise=1, gps-noise=2,
             phantom=0.01, phantom=0.05, phantom=0.1,
             sensor-burst=0.005, sensor-burst=0.01, sensor-burst=0.02,
             anomaly-noise=0.25, anomaly-noise=0.5, anomaly-noise=1,
             anomaly-dropout=0.1, anomaly-dropout=0.3, anomaly-dropout=0.5,
             anomaly-stuck=0.1, anomaly-stuck=0.3, anomaly-stuck=0.5]
  configurations:
    - {size: 32, obstacles: 128}
    - {size: 32, obstacles: 256}
  episodes: 1000
  suites: [edge-cases]
  suite_settings: [sensor-miss=0.01, wind=0.05, gps-noise=1, phantom=0.05,
                   sensor-burst=0.01, anomaly-noise=0.5, anomaly-dropout=0.3, anomaly-stuck=0.3]

quick:
  episodes: 50
  fault_episodes: 50
