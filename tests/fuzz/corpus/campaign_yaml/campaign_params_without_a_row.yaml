# Parameters whose relation table lacks a row the scenario's plan needs (pick-up): refused
# before any worker starts, naming the scenario's plan step.
name: params_without_a_row
master_seed: 1
episodes: 4
timeout_s: 60
params: ../../tests/data/malformed/params_without_pick_up_row.yaml
scenarios:
  - {path: ../transport.yaml, weight: 1}
randomisation:
  faults:
    none: {weight: 1}
