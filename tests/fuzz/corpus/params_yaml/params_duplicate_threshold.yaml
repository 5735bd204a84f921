# Two thresholds: yaml-cpp alone would keep the first.
version: 2
threshold: 0.5
threshold: 0.1
