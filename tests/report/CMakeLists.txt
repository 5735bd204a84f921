# Scoring of campaigns: hand-built records against hand-computed matrices and metrics;
# OpenCV decodes the PNGs back.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgcodecs)
faultline_test(report_test SOURCES report_test.cc LIBS faultline_tools opencv_core opencv_imgcodecs)
