# scoring: campaign records in, judgement out: labels and predictions, confusion matrices,
# metrics, calibration of the posteriors, the report (report.md, report.html) and its
# figures, belief timelines of recorded episodes, and calibration of the isolator's
# parameters from labelled records. Needs no simulator. OpenCV draws the PNG figures and
# stays private; the params loader reads the parameters the timelines need.
set(SUBSYS_DEPS faultline::record faultline::isolation)
faultline_module(scoring
  SOURCES
    src/scoring.cc
    src/report.cc
    src/plots.cc
    src/calibration_records.cc
    src/reisolation.cc
    src/feature_replay.cc
    src/evidence.cc
    src/drawing.cc
    src/timeline.cc
    src/report_html.cc
  PUBLIC_DEPS ${SUBSYS_DEPS}
  PRIVATE_DEPS faultline::common faultline::isolation_yaml fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs)
