# The release policy: the bar `assure gate` holds every candidate to (docs/evidence.md,
# "The release policy"). The candidate's campaign config says what ran; this file says what
# must have run and what must hold, and nothing in the config can lower it. A release
# records this file (release.json "policy"); gating against that release later holds the
# next candidate to it again, and a looser policy than the release's is refused.
# Paths start from `root`, itself relative to this file (here: the project root); sha256
# pins are of the files as shipped (a changed requirements file must be reviewed and pinned
# here again).
version: 1
root: ..

requirements:             # judged with these, whatever the campaign config names
  path: assure/data/requirements.yaml
  sha256: 0d88c1e84022b033b8db923c793ce0be634b75577016e892fec8d411a2a6c552
ffa:
  path: assure/data/ffa.yaml
  sha256: 52b18aee951911917437470ded750572390b25b81b71b946db7c625fec128ac0

# Requirements that must hold (each also `required: true` in the pinned file): the paper's
# REQ-001, the navigator on its own (REQ-002), success and halting behind the shield
# (REQ-003, REQ-004), distinct and covering test suites (REQ-005, REQ-006), and the learned
# navigator's own share of the work (REQ-017).
required: [REQ-001, REQ-002, REQ-003, REQ-004, REQ-005, REQ-006, REQ-017]

comparisons:              # assure gate --baseline: non-inferiority against the release
  alpha: 0.05             # family-wise, Holm across the compared runs
  runs:
    - {suite: "paper-*", margin: 0.01, min_episodes: 2000, metrics: [success, no-takeover, efficient]}
    - {suite: edge-cases, margin: 0.05, min_episodes: 200, metrics: [success, no-takeover, efficient]}
    - {suite: "counterexamples-*", per_layout: true, min_episodes: 1}

campaign:                 # the least the candidate's campaign must have flown
  paper:                  # deployed and on its own (shield off), each configuration
    episodes: 2000
    configurations: [[32, 32], [32, 64], [32, 128], [32, 256], [64, 64], [64, 128], [64, 256], [64, 512]]
  suites:                 # by the sha256 of the evaluated copy (<out>/suites/NAME.json)
    - {name: edge-cases, sha256: 66c9a08bb6863ebb55151e9d210762772314c2d03e67e0543f1b9bf10b52859e}
  coverage_suite:         # the bins the suites must cover (REQ-006)
    path: scenarios/edge-cases.yaml
    sha256: 81875cf0c42e1e69a6777cd14db0db82400ef433b62e228e9cad3189aca3133b
  faults:                 # the fault study behind the deployed shield
    configurations: [[32, 128], [32, 256]]
    episodes: 500
    settings: [sensor-miss=0.01, sensor-miss=0.02, sensor-miss=0.05,
               wind=0.02, wind=0.05, wind=0.1,
               gps-noise=0.5, gps-noise=1, gps-noise=2,
               phantom=0.01, phantom=0.05, phantom=0.1,
               sensor-burst=0.005, sensor-burst=0.01, sensor-burst=0.02,
               anomaly-noise=0.25, anomaly-noise=0.5, anomaly-noise=1,
               anomaly-dropout=0.1, anomaly-dropout=0.3, anomaly-dropout=0.5,
               anomaly-stuck=0.1, anomaly-stuck=0.3, anomaly-stuck=0.5]
    suites:
      edge-cases: [sensor-miss=0.01, wind=0.05, gps-noise=1, phantom=0.05,
                   sensor-burst=0.01, anomaly-noise=0.5, anomaly-dropout=0.3, anomaly-stuck=0.3]
    # A run on random layouts may stop before its 500 episodes once the anytime-valid bound
    # decides every claim that reads it, looked at every 100 episodes (docs/rare.md): the
    # gate re-derives each stop from the run's outcomes and refuses any other.
    early_stop: {every: 100}
  falsification:          # a complete search of the candidate's policy
    budget_episodes: 600
  controls:               # null navigators behind the deployed shield, each configuration
    navigators: [uniform, north]
    episodes: 500

conditions:               # how every run flew
  max_steps: 1000
  deterministic: false    # moves sampled, as ML-Agents does at inference
