# Scoring of campaigns: hand-built records against hand-computed matrices and metrics
# (OpenCV decodes the PNGs back); calibration counts from records; belief timelines and
# report.html on recorded episodes (tests/data/records); the evidence each fault's model saw.
faultline_test(scoring_report_test SOURCES report_test.cc LIBS faultline::scoring opencv_core opencv_imgcodecs)
faultline_test(scoring_calibrate_test SOURCES calibrate_test.cc LIBS faultline::scoring faultline::isolation_yaml fmt::fmt)
faultline_test(scoring_reisolation_test SOURCES reisolation_test.cc LIBS faultline::scoring faultline::isolation_yaml)
faultline_test(scoring_timeline_test SOURCES timeline_test.cc
               LIBS faultline::scoring faultline::isolation_yaml opencv_core opencv_imgcodecs)
faultline_test(scoring_report_html_test SOURCES report_html_test.cc LIBS faultline::scoring faultline::isolation_yaml)
faultline_test(scoring_evidence_test SOURCES evidence_test.cc LIBS faultline::scoring faultline::isolation_yaml)
