# learned: the learned baseline isolator ("forest"): a random forest (OpenCV ml::RTrees)
# over the symbol frequencies of an episode record's features, trained by `faultline
# calibrate`, saved beside the parameter file, run in the loop and on records. Needs no
# simulator; OpenCV stays private (no cv:: type in the public header).
set(SUBSYS_DEPS faultline::record faultline::isolation)
faultline_module(learned
  SOURCES
    src/forest.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS faultline::common fmt::fmt opencv_core opencv_ml)
