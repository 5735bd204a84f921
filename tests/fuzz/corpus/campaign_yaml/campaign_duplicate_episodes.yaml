# Two episode counts: yaml-cpp alone would keep the first.
name: duplicate_episodes
master_seed: 1
episodes: 10
episodes: 1000000
