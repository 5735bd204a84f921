# The forest baseline: its feature vector on a hand-built record, training on a separable
# synthetic set, save/load round trip, determinism, bad files.
faultline_test(learned_test SOURCES forest_test.cc LIBS faultline::learned faultline::record faultline::common)
