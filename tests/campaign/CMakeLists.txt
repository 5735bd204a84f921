# The campaign engine: episode derivation and campaign files in-process; the process pool,
# watchdog, resume and merge through the real `faultline` program.
faultline_test(campaign_spec_test SOURCES campaign_spec_test.cc LIBS faultline::campaign_spec faultline::isolation_yaml)
faultline_test(campaign_process_test SOURCES campaign_process_test.cc LIBS faultline::record)
add_dependencies(campaign_process_test faultline)
# `faultline replay` and the episode video through the real program (decoded with OpenCV).
faultline_test(replay_process_test SOURCES replay_process_test.cc
  LIBS opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio fmt::fmt)
add_dependencies(replay_process_test faultline)
