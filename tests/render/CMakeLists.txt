# OSMesa camera and depth noise model, on hand-built scenes.
faultline_test(render_test
  SOURCES camera_test.cc depth_noise_test.cc
  LIBS faultline::sim)
