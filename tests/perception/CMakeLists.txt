# Perception on the testbed's reference scenes rendered by the real OSMesa camera
# (OpenCV reads the debugging PNGs back).
faultline_test(perception_test
  SOURCES perception_test.cc layouts_test.cc params_test.cc markers_test.cc
  LIBS faultline::testbed faultline::perception opencv_core opencv_imgcodecs)
