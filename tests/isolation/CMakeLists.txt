# Isolation core against independent truth: brute-force enumeration of small
# (H)HMMs, hand-computed paper-mode examples, isolateModels behaviour, replay.
faultline_test(isolation_hmm_test
  SOURCES hmm_test.cc
  LIBS faultline::isolation)
faultline_test(isolation_hhmm_bruteforce_test
  SOURCES hhmm_bruteforce_test.cc
  LIBS faultline::isolation)
faultline_test(isolation_isolator_test
  SOURCES isolator_test.cc
  LIBS faultline::isolation)
# Separate executable: it replaces the global operator new/delete to count
# allocations, which must not leak into the other suites.
faultline_test(isolation_isolator_alloc_test
  SOURCES isolator_alloc_test.cc
  LIBS faultline::isolation)
faultline_test(isolation_features_test
  SOURCES features_test.cc
  LIBS faultline::isolation)
faultline_test(isolation_calibration_test
  SOURCES calibration_test.cc
  LIBS faultline::isolation)
faultline_test(isolation_baselines_test
  SOURCES baselines_test.cc
  LIBS faultline::isolation)
faultline_test(isolation_probability_map_test
  SOURCES probability_map_test.cc
  LIBS faultline::isolation)
