# Scoring of campaigns: hand-built records against hand-computed matrices and metrics
# (OpenCV decodes the PNGs back); calibration counts from records.
faultline_test(scoring_report_test SOURCES report_test.cc LIBS faultline::scoring opencv_core opencv_imgcodecs)
faultline_test(scoring_calibrate_test SOURCES calibrate_test.cc LIBS faultline::scoring)
faultline_test(scoring_reisolation_test SOURCES reisolation_test.cc LIBS faultline::scoring faultline::isolation_yaml)
