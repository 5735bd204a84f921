# scoring: campaign records in, judgement out: labels and predictions, confusion matrices,
# metrics, calibration of the posteriors, the report and its figures, and calibration of
# the isolator's parameters from labelled records. Needs no simulator. OpenCV draws the
# PNG figures and stays private.
set(SUBSYS_DEPS faultline::record faultline::isolation)
faultline_module(scoring
  SOURCES
    src/scoring.cc
    src/report.cc
    src/plots.cc
    src/calibration_records.cc
    src/reisolation.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS faultline::common fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs)
