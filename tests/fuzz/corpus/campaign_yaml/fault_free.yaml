# Fault-free episodes only: the perception-driven monitor's false alarms and the
# success rate of the bundled scenarios under pose jitter (100 episodes per scenario on
# average; the scenario of each episode is drawn by weight).
#   faultline campaign scenarios/campaigns/fault_free.yaml --out runs/fault_free --jobs 2
# Format: tools/src/campaign/campaign_spec.h. Paths are relative to this file.
name: fault_free
master_seed: 4242
episodes: 300
timeout_s: 300
params: ../params/default.yaml
scenarios:
  - {path: ../transport.yaml, weight: 1}
  - {path: ../table.yaml, weight: 1}
  - {path: ../blocks_tower.yaml, weight: 1}
randomisation:
  jitter: {position_m: 0.03, yaw_deg: 10}
  multiple_probability: 0.0
  faults:
    none: {weight: 1}
