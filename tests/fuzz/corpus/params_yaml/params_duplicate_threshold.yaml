# Two thresholds: yaml-cpp alone would keep the first.
version: 1
threshold: 0.5
threshold: 0.1
